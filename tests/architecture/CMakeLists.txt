# The include rules between folders (include_rules.txt).
indisim_add_test(NAME include_rules_test LABEL unit SOURCES include_rules_test.cpp)
target_compile_definitions(include_rules_test PRIVATE INDISIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
