# Writes ${OUT}: `#define CIPHER_COMMIT "<short hash>[-dirty]"`, the commit the build's sources are
# at, for cipher-bench's results.csv. From git when ${SRC} is a checkout (with -dirty when files
# differ from it), else from cmake/commit.txt, which `git archive` fills in (export-subst in
# .gitattributes); "unknown" when neither says. Run at every build; rewrites ${OUT} only when the
# value changed, so an unchanged commit rebuilds nothing.
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SRC}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" rev-parse --short=7 HEAD
                  OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
  if(NOT failed AND hash)
    set(commit "${hash}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(changes)
      set(commit "${commit}-dirty")
    endif()
  endif()
else()
  file(READ "${SRC}/cmake/commit.txt" archived)
  string(STRIP "${archived}" archived)
  if(archived AND NOT archived MATCHES "Format")
    set(commit "${archived}")
  endif()
endif()
set(text "#pragma once\n#define CIPHER_COMMIT \"${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
