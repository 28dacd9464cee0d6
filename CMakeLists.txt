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
if(TLSPH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TLSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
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
add_library(tlsph_lib SHARED ${TLSPH_SOURCES})
set_target_properties(tlsph_lib PROPERTIES OUTPUT_NAME tlsph)
target_include_directories(tlsph_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(tlsph_lib PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_compile_definitions(tlsph_lib PUBLIC TLSPH_VERSION="${PROJECT_VERSION}"
  TLSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(tlsph_lib
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunlinsolpcg SUNDIALS::sunlinsolspgmr
          ${HDF5_LIBRARIES} ${VTK_LIBRARIES})
target_include_directories(tlsph_lib PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(tlsph_lib PRIVATE ${HDF5_DEFINITIONS})
vtk_module_autoinit(TARGETS tlsph_lib MODULES ${VTK_LIBRARIES})

add_executable(tlsph app/main.cpp)
target_link_libraries(tlsph PRIVATE tlsph_lib CLI11::CLI11)

if(TLSPH_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

enable_testing()
add_subdirectory(tests)
if(TLSPH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
