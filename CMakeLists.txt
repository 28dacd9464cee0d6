cmake_minimum_required(VERSION 3.25)
# C is enabled because FindHDF5 probes the C compiler wrappers.
project(tlsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TLSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TLSPH_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(TLSPH_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(TLSPH_ASAN_TESTS "Also build and run the unit tests under ASan + UBSan" ON)
option(TLSPH_TSAN_TESTS
       "Also build a ThreadSanitizer tree with clang (build/tsan) to run the OpenMP loops in" ON)
# Set in that tree only (it is this project again, built by the one above).
option(TLSPH_TSAN_TREE "This is the ThreadSanitizer tree" OFF)
# The build machine is the machine that runs (a source build): let the compiler use its vector
# units and FMA. bench/README.md gives the measured gain.
option(TLSPH_NATIVE "Compile for the build machine's instruction set (-march=native)" ON)
if(TLSPH_NATIVE)
  # AVX-512 off: GCC 12 warns falsely (maybe-uninitialized) inside its AVX-512 intrinsics that
  # Eigen uses, and on this AMD EPYC the 512-bit units are double-pumped 256-bit ones anyway.
  add_compile_options(-march=native -mno-avx512f)
endif()
set(TLSPH_ASAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
if(TLSPH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TLSPH_TSAN_TREE)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
if(TLSPH_SANITIZE)  # everything instrumented, e.g. to run the command line under ASan
  add_compile_options(${TLSPH_ASAN_FLAGS})
  add_link_options(${TLSPH_ASAN_FLAGS})
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode nvecserial sunlinsolpcg sunlinsolspgmr)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(GTest REQUIRED)

# One shared library holds the framework, the physics modules and the coupling objects. It is
# shared (not static) so that the self-registration objects in each module's source file are
# always linked in: a static archive would drop translation units nobody references.
file(GLOB_RECURSE TLSPH_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/framework/*.cpp
  ${PROJECT_SOURCE_DIR}/physics/*.cpp
  ${PROJECT_SOURCE_DIR}/coupling/*.cpp)
function(tlsph_add_library target output_name)
  add_library(${target} SHARED ${TLSPH_SOURCES})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output_name})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${HDF5_INCLUDE_DIRS})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  target_compile_definitions(${target} PUBLIC TLSPH_VERSION="${PROJECT_VERSION}"
    TLSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PRIVATE ${HDF5_DEFINITIONS})
  target_link_libraries(${target}
    PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp nlohmann_json::nlohmann_json
    PRIVATE SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunlinsolpcg SUNDIALS::sunlinsolspgmr
            ${HDF5_LIBRARIES} ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

tlsph_add_library(tlsph_lib tlsph)
if(TLSPH_ASAN_TESTS)
  # The same library, instrumented, for the asan_* unit tests (-O1 keeps the reports readable
  # and the tests fast).
  tlsph_add_library(tlsph_lib_asan tlsph_asan)
  target_compile_options(tlsph_lib_asan PRIVATE ${TLSPH_ASAN_FLAGS} -O1)
  target_link_options(tlsph_lib_asan PUBLIC ${TLSPH_ASAN_FLAGS})
endif()

# The command line is two executables: `tlsph`, a C launcher that sets the huge-page malloc
# tunable and executes `tlsph-main` beside it, the program proper (app/launcher.c says why).
add_executable(tlsph_main app/main.cpp)
set_target_properties(tlsph_main PROPERTIES OUTPUT_NAME tlsph-main)
target_link_libraries(tlsph_main PRIVATE tlsph_lib CLI11::CLI11)
add_executable(tlsph app/launcher.c)
target_include_directories(tlsph PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(tlsph PRIVATE -Wall -Wextra)
add_dependencies(tlsph tlsph_main)

enable_testing()
if(TLSPH_FUZZ OR TLSPH_ASAN_TESTS)
  add_subdirectory(tools/fuzz)
endif()
add_subdirectory(tests)

# ThreadSanitizer over the OpenMP loops. GCC's libgomp is not instrumented, so TSan reports its
# every barrier as a race; LLVM's OpenMP runtime with its Archer tool tells TSan what the
# barriers, reductions and critical sections order. So a second tree of this project, built
# with clang against libomp (Debian 12: clang-14, libomp-14-dev, libclang-rt-14-dev), holds
# the command line and the threaded unit tests, and the `tsan` tests (tests/tsan/run.sh) run
# them on two threads, failing on any report. Its build is part of the default target (under
# 3 minutes from clean on two cores, seconds when up to date), not of `tlsph`.
if(TLSPH_TSAN_TESTS AND NOT TLSPH_TSAN_TREE)
  find_program(TLSPH_TSAN_CC NAMES clang-14)
  find_program(TLSPH_TSAN_CXX NAMES clang++-14)
  find_library(TLSPH_ARCHER NAMES archer PATHS /usr/lib/llvm-14/lib NO_DEFAULT_PATH)
  find_library(TLSPH_TSAN_LIBOMP NAMES omp PATHS /usr/lib/llvm-14/lib NO_DEFAULT_PATH)
  set(tsan_runtime "")
  if(TLSPH_TSAN_CXX)  # clang prints the bare name when it has no such file
    execute_process(COMMAND ${TLSPH_TSAN_CXX} -print-file-name=libclang_rt.tsan-x86_64.a
                    OUTPUT_VARIABLE tsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${tsan_runtime}" OR NOT EXISTS "${tsan_runtime}")
      set(tsan_runtime "")
    endif()
  endif()
  if(TLSPH_TSAN_CC AND TLSPH_TSAN_CXX AND TLSPH_ARCHER AND TLSPH_TSAN_LIBOMP AND tsan_runtime)
    include(ExternalProject)
    include(ProcessorCount)
    ProcessorCount(tsan_jobs)
    if(tsan_jobs LESS 1)
      set(tsan_jobs 1)
    endif()
    set(tsan_tree ${CMAKE_BINARY_DIR}/tsan)
    # The unit tests of the threaded loops that tests/tsan/run.sh runs (it is given this list),
    # and the command line for its case runs: all the tree builds.
    set(tsan_unit_tests test_internal_force_pairs test_row_blocks test_tool_contact
        test_body_contact test_thermal_units test_mechanics_module test_stability_guards)
    list(TRANSFORM tsan_unit_tests PREPEND "--target;" OUTPUT_VARIABLE tsan_target_args)
    ExternalProject_Add(tlsph_tsan
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${tsan_tree}
      # Stamps inside the tree: deleting build/tsan makes the next build configure it again.
      STAMP_DIR ${tsan_tree}/stamp
      TMP_DIR ${tsan_tree}/tmp
      # -O1 with line tables (TSan's advice; its reports name file and line): the tree builds
      # in 162 s instead of 210 s at -O2 -g, and its tests take 59 s instead of 55 s.
      CMAKE_ARGS -DCMAKE_C_COMPILER=${TLSPH_TSAN_CC} -DCMAKE_CXX_COMPILER=${TLSPH_TSAN_CXX}
                 -DCMAKE_BUILD_TYPE=RelWithDebInfo
                 "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only"
                 "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only"
                 -DTLSPH_TSAN_TREE=ON -DTLSPH_TSAN_TESTS=OFF
                 -DTLSPH_ASAN_TESTS=OFF -DTLSPH_BUILD_BENCH=OFF -DTLSPH_NATIVE=${TLSPH_NATIVE}
      BUILD_COMMAND ${CMAKE_COMMAND} --build ${tsan_tree} -j ${tsan_jobs} --target tlsph
                    ${tsan_target_args}
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON)  # its own build decides what is out of date
    set(tsan_run bash ${PROJECT_SOURCE_DIR}/tests/tsan/run.sh)
    add_test(NAME tsan.units COMMAND ${tsan_run} units ${tsan_tree} ${TLSPH_ARCHER}
                                     ${PROJECT_SOURCE_DIR} ${tsan_unit_tests})
    add_test(NAME tsan.cases COMMAND ${tsan_run} cases ${tsan_tree} ${TLSPH_ARCHER}
                                     ${PROJECT_SOURCE_DIR})
    foreach(mode units cases)
      # Two threads each: ctest -j2 runs nothing beside it.
      set_tests_properties(tsan.${mode} PROPERTIES LABELS tsan PROCESSORS 2 TIMEOUT 900)
    endforeach()
  else()
    message(WARNING "tlsph: no ThreadSanitizer tests: they need clang-14, libomp-14-dev and "
                    "libclang-rt-14-dev (tools/setup.sh installs them), or -DTLSPH_TSAN_TESTS=OFF")
  endif()
endif()
if(TLSPH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
