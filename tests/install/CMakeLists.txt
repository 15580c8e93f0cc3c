# plugins/template built out of tree against the installed package, loaded and run.
add_test(NAME install.template_out_of_tree
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/template_out_of_tree.sh"
                 "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(install.template_out_of_tree PROPERTIES TIMEOUT 600)
