find_package(GTest REQUIRED)
include(GoogleTest)

# Shared by every test: the shipped robot files and the built executables.
add_library(hopsim_test_support INTERFACE)
target_include_directories(hopsim_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(hopsim_test_support INTERFACE
  HOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HOPSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(hopsim_test_support INTERFACE hopsim_run GTest::gtest_main)

# In the sanitizer build every test reads the leak suppressions (see the file for why).
set(HOPSIM_TEST_PROPERTIES "")
if(HOPSIM_SANITIZE)
  set(HOPSIM_TEST_PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan_suppressions.txt:print_suppressions=0")
endif()

# hopsim_add_test(NAME LABELS <labels...> SOURCES <files...> [TIMEOUT s])
function(hopsim_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS;SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hopsim_test_support ${T_LIBRARIES})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  gtest_discover_tests(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} ${HOPSIM_TEST_PROPERTIES} DISCOVERY_TIMEOUT 30)
  # gtest_discover_tests keeps only the first of several LABELS, so a script
  # ctest includes after discovery labels every test the target holds.
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_script}
       "foreach(test IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${T_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()

add_subdirectory(unit)
add_subdirectory(monopod)
add_subdirectory(cli)
add_subdirectory(soak)
add_subdirectory(render)
if(HOPSIM_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HOPSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(biped)
add_subdirectory(study)
add_subdirectory(quadruped)
add_subdirectory(tracking)
add_subdirectory(transitions)
add_subdirectory(terrain)
