# libFuzzer harnesses (CIPHER_FUZZ=ON, clang only): one executable per tests/fuzz/<name>.cpp,
# named fuzz_<name>, its seed corpus in corpus/<name>/. `cmake --build B --target cipher_fuzz`
# builds them all and only what they need. How to run them: README.md here, scripts/fuzz.sh.

add_custom_target(cipher_fuzz)

function(cipher_fuzzer name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  cipher_warnings(fuzz_${name})
  add_dependencies(cipher_fuzz fuzz_${name})
endfunction()

# The file parsers (cipher_core only).
cipher_fuzzer(instance cipher_core)
cipher_fuzzer(plan cipher_core)

if(NOT CIPHER_WITH_DDS)
  return()  # no wire types
endif()

# The wire decoders (protocol::decodeSample, as the readers decode) and what the receiving
# process does with a sample: admission for goals, event mapping for feedback, result reassembly.
foreach(name goal goal_response feedback server_status cancel_request cancel_response result_request result_parts)
  cipher_fuzzer(${name} cipher_protocol)
endforeach()

# cipher_fuzz_seeds OUTDIR: writes the wire harnesses' seed corpora (committed in corpus/).
add_executable(cipher_fuzz_seeds seeds/make_seeds.cpp)
target_link_libraries(cipher_fuzz_seeds PRIVATE cipher_protocol)
cipher_warnings(cipher_fuzz_seeds)
