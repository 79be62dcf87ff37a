# Repository.SelfContained: no tracked file refers to a document or a path outside the repository
# (the reference manual is docs/reference/). A script over the source tree, so it needs no build.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Repository.SelfContained
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/self_contained_check.py
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(Repository.SelfContained PROPERTIES LABELS unit TIMEOUT 60)
else()
  message(STATUS "python3 not found: test Repository.SelfContained not added")
endif()
