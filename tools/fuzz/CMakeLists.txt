# Two ways to build the fuzz targets:
# - TLSPH_FUZZ (clang only): libFuzzer executables for fuzzing; configure a separate build with
#     CC=clang CXX=clang++ cmake -S . -B build-fuzz -DTLSPH_FUZZ=ON
#   The library is then instrumented with -fsanitize=fuzzer-no-link,address,undefined.
# - TLSPH_ASAN_TESTS (any compiler, the default build): the same targets linked with
#   replay_main.cpp against the ASan + UBSan library, and one ctest test per corpus that replays
#   every committed input (label `asan`), so each ctest run re-checks what fuzzing found.
foreach(target fuzz_case_file fuzz_particle_file)
  if(TLSPH_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE tlsph_lib)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  elseif(TLSPH_ASAN_TESTS)
    string(REPLACE "fuzz_" "" corpus ${target})
    set(replay replay_${corpus})
    add_executable(${replay} ${target}.cpp replay_main.cpp)
    target_link_libraries(${replay} PRIVATE tlsph_lib_asan)
    target_compile_options(${replay} PRIVATE ${TLSPH_ASAN_FLAGS})
    target_link_options(${replay} PRIVATE ${TLSPH_ASAN_FLAGS})
    add_test(NAME asan.fuzz_replay.${corpus}
             COMMAND ${replay} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
    set_tests_properties(asan.fuzz_replay.${corpus} PROPERTIES LABELS "asan;fuzz"
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endforeach()
