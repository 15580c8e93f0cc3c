# Tests through the installed-like build tree: the CLI, every built-in plugin, the install.
add_subdirectory(support)
add_subdirectory(cli)
add_subdirectory(analytic)
add_subdirectory(regression)
add_subdirectory(io)
add_subdirectory(plugins)
add_subdirectory(install)

# Every shipped example runs a few steps (docs/examples/*.json).
file(GLOB examples CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/examples/*.json")
foreach(example IN LISTS examples)
  get_filename_component(name "${example}" NAME_WE)
  add_test(NAME example.${name}
           COMMAND quicksand run "${example}" --output "${CMAKE_CURRENT_BINARY_DIR}/examples/${name}"
                   --overwrite --set /run/duration=1e-4 --set /run/output/progress=none)
endforeach()

# docs/cases.md's reference part is generated from the schemas: it must match them.
add_test(NAME docs.cases_up_to_date
         COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/gen_docs.sh" --check "$<TARGET_FILE:quicksand>")
