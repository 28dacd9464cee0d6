# Every tests/unit/*.cpp and tests/verification/*.cpp is one GoogleTest executable. Unit tests are
# labelled `unit` (fast, run while iterating: ctest -L unit); verification tests, which check the
# physics against an independent reference and may take longer, are labelled `verification`.
include(GoogleTest)
foreach(kind unit verification)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*.cpp)
  foreach(src ${test_sources})
    get_filename_component(test_name ${src} NAME_WE)
    add_executable(${test_name} ${src})
    target_link_libraries(${test_name} PRIVATE tlsph_lib GTest::gtest GTest::gtest_main
                          ${HDF5_LIBRARIES} ${VTK_LIBRARIES})
    target_include_directories(${test_name} PRIVATE ${HDF5_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${test_name} PRIVATE
      TLSPH_BINARY="$<TARGET_FILE:tlsph>"
      TLSPH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
    add_dependencies(${test_name} tlsph)
    gtest_discover_tests(${test_name} PROPERTIES LABELS ${kind} DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()
