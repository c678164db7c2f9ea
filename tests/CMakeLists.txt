find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer: tests/<layer>/*.cpp, mirroring src/<layer>.
function(aniso_test_layer name)
  cmake_parse_arguments(T "" "" "DEPS;LABELS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${name} ${srcs})
  target_link_libraries(test_${name} PRIVATE ${T_DEPS} aniso_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    ANISO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANISO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(T_LABELS)
    # One ctest case for the whole executable: gtest_discover_tests's PROPERTIES flattens a label
    # list, so "stress;slow" gave the stress the label "stress" alone and `-LE slow` (make
    # sanitize, make test-fast) ran it anyway.
    add_test(NAME ${name} COMMAND test_${name})
    set_tests_properties(${name} PROPERTIES LABELS "${name};${T_LABELS}" TIMEOUT 1500)
  else()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
  endif()
endfunction()

file(GLOB support_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(aniso_test_support STATIC ${support_srcs})
target_include_directories(aniso_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(aniso_test_support PUBLIC aniso_mesh GTest::gtest)

aniso_test_layer(core DEPS aniso_core)
aniso_test_layer(expr DEPS aniso_expr)
aniso_test_layer(mesh DEPS aniso_mesh)
aniso_test_layer(metric DEPS aniso_metric Eigen3::Eigen)
aniso_test_layer(io DEPS aniso_io)
aniso_test_layer(model DEPS aniso_model)
aniso_test_layer(adapt DEPS aniso_adapt aniso_io)
aniso_test_layer(fem DEPS aniso_fem aniso_io)
aniso_test_layer(stress DEPS aniso_adapt aniso_io LABELS slow)  # the randomized stress driver (issue 15)
aniso_test_layer(pipeline DEPS aniso_pipeline)
aniso_test_layer(parallel DEPS aniso_parallel)

# Command-line and acceptance tests are shell scripts run against the built binary.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
list(FILTER cli_tests EXCLUDE REGEX "/lib\\.sh$")  # the helpers the scripts source, not a test
foreach(t ${cli_tests})
  get_filename_component(tname ${t} NAME_WE)
  add_test(NAME cli.${tname} COMMAND bash ${t} $<TARGET_FILE:aniso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${tname} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
file(GLOB acc_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/acceptance/*.sh)
foreach(t ${acc_tests})
  get_filename_component(tname ${t} NAME_WE)
  add_test(NAME acceptance.${tname} COMMAND bash ${t} $<TARGET_FILE:aniso> ${PROJECT_SOURCE_DIR})
  set_tests_properties(acceptance.${tname} PROPERTIES LABELS "acceptance;slow" TIMEOUT 600)
endforeach()

# The Python module's tests (pytest, Debian's python3-pytest), one ctest case per file, with the
# package imported from the build and the command line beside it (the bit-for-bit comparisons)
if(TARGET _aniso)
  file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${py_tests})
    get_filename_component(tname ${t} NAME_WE)
    add_test(NAME python.${tname} COMMAND ${ANISO_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${tname} PROPERTIES LABELS python TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ANISO_BIN=$<TARGET_FILE:aniso>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
