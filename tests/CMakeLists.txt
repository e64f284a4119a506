# tests: one doctest executable per module, each registered with CTest.
# tests/<module>/*.cpp make knot_tests_<module>; main.cpp supplies doctest's main.
function(knot_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(knot_tests_${module} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${sources})
  target_link_libraries(knot_tests_${module} PRIVATE doctest::doctest knot_reference knot_warnings ${ARGN})
  target_compile_definitions(knot_tests_${module} PRIVATE
    KNOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    KNOT_BINARY="$<TARGET_FILE:knot>"
    KNOT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(knot_tests_${module} knot)
  add_test(NAME ${module} COMMAND knot_tests_${module})
endfunction()

knot_module_tests(splines knot_splines)
if(TARGET knot_engine)
  knot_module_tests(engine knot_engine)
endif()
if(TARGET knot_effects)
  knot_module_tests(effects knot_effects knot_engine)
endif()
knot_module_tests(tools knot_splines)
