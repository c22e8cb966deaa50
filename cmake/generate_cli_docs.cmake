# cmake -DCLI=path/to/hominglab-cli -DOUT=dir -P generate_cli_docs.cmake
# Writes OUT/man/man1/*.1.gz (gzip -9n: reproducible, as Debian wants them) and
# OUT/bash-completion/completions/hominglab-cli. LeakSanitizer is off for these runs of a
# sanitizer build: a report would fail the build, and the tests cover the same code.
set(ENV{ASAN_OPTIONS} "detect_leaks=0")
set(man ${OUT}/man/man1)
file(REMOVE_RECURSE ${man})
execute_process(COMMAND ${CLI} man --out ${man} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hominglab-cli man failed (${rc}): ${err}")
endif()
file(GLOB pages ${man}/*.1)
execute_process(COMMAND gzip -9nf ${pages} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip of the manual pages failed (${rc})")
endif()
file(MAKE_DIRECTORY ${OUT}/bash-completion/completions)
execute_process(COMMAND ${CLI} completion OUTPUT_FILE ${OUT}/bash-completion/completions/hominglab-cli.tmp
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hominglab-cli completion failed (${rc})")
endif()
file(RENAME ${OUT}/bash-completion/completions/hominglab-cli.tmp ${OUT}/bash-completion/completions/hominglab-cli)
