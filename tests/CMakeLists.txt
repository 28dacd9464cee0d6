# Every tests/unit/*.cpp and tests/verification/*.cpp is one GoogleTest executable. Unit tests are
# labelled `unit` (fast, run while iterating: ctest -L unit); verification tests, which check the
# physics against an independent reference and may take longer, are labelled `verification`.
# With TLSPH_ASAN_TESTS the unit tests are built a second time against an AddressSanitizer +
# UndefinedBehaviorSanitizer build of the library and run as `asan_*` tests (label `asan`), so
# the ordinary ctest run checks them under the sanitizers too.
include(GoogleTest)

function(tlsph_add_test name src lib label)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${lib} GTest::gtest GTest::gtest_main
                        ${HDF5_LIBRARIES} ${VTK_LIBRARIES})
  target_include_directories(${name} PRIVATE ${HDF5_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TLSPH_BINARY="$<TARGET_FILE:tlsph>"
    TLSPH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_dependencies(${name} tlsph)
  # ctest -j2 runs two tests at once on a 2-core machine: one OpenMP thread each, or the
  # spinning OpenMP barriers of two oversubscribed tests slow both by an order of magnitude.
  gtest_discover_tests(${name} TEST_PREFIX "${ARGN}" PROPERTIES LABELS ${label}
                       ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(kind unit verification)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*.cpp)
  foreach(src ${test_sources})
    get_filename_component(test_name ${src} NAME_WE)
    tlsph_add_test(${test_name} ${src} tlsph_lib ${kind})
    if(kind STREQUAL "unit" AND TLSPH_ASAN_TESTS)
      tlsph_add_test(asan_${test_name} ${src} tlsph_lib_asan asan "asan.")
      target_compile_options(asan_${test_name} PRIVATE ${TLSPH_ASAN_FLAGS})
      target_link_options(asan_${test_name} PRIVATE ${TLSPH_ASAN_FLAGS})
    endif()
  endforeach()
endforeach()
