# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DTLSPH_FUZZ=ON
# The library is then instrumented with -fsanitize=fuzzer-no-link,address,undefined.
foreach(target fuzz_case_file fuzz_particle_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE tlsph_lib)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
