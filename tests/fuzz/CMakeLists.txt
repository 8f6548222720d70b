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
