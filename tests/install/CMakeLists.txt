# The installed package, used as a third party would: one install (the fixture), then plugins/
# template and each worked example of docs/plugins.md built out of tree against it, each running
# its own GoogleTest tests with the installed test support.
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
add_test(NAME install.package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_package.sh" "${PROJECT_BINARY_DIR}" "${prefix}")
set_tests_properties(install.package PROPERTIES FIXTURES_SETUP quicksand_install TIMEOUT 300)

add_test(NAME install.template_out_of_tree
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/template_out_of_tree.sh"
                 "${prefix}" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/template" "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install.template_out_of_tree PROPERTIES FIXTURES_REQUIRED quicksand_install TIMEOUT 600)

foreach(example drag_law contact_law probe controller)
  add_test(NAME install.example_${example}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/example_out_of_tree.sh" "${prefix}"
                   "${PROJECT_SOURCE_DIR}/docs/plugins/examples/${example}" "${CMAKE_CURRENT_BINARY_DIR}/${example}"
                   "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(install.example_${example} PROPERTIES FIXTURES_REQUIRED quicksand_install TIMEOUT 600)
endforeach()
