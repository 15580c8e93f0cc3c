# Tests through the installed-like build tree: the CLI, every built-in plugin, the install.
add_subdirectory(support)
add_subdirectory(cli)
add_subdirectory(analytic)
add_subdirectory(regression)
add_subdirectory(io)
add_subdirectory(figures)
add_subdirectory(schema)
add_subdirectory(fuzz)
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

# The default example: its stage starts from the shipped layer (a few steps).
set(sheared_layer "${PROJECT_SOURCE_DIR}/docs/examples/sheared_layer")
add_test(NAME example.sheared_layer
         COMMAND bash -c "xz -dc '${sheared_layer}/layer.qsc.xz' > '${CMAKE_CURRENT_BINARY_DIR}/layer.qsc' && \
'$<TARGET_FILE:quicksand>' run '${sheared_layer}/pressurize.json' --from '${CMAKE_CURRENT_BINARY_DIR}/layer.qsc' \
--reset shear --reset rotation --output '${CMAKE_CURRENT_BINARY_DIR}/examples/sheared_layer' --overwrite \
--set /run/duration=2e-4 --set /run/output/progress=none")
# The micromechanics check case (docs/plugins/probe/stress.md) from the same layer, a few steps.
add_test(NAME example.sheared_layer_steady_shear
         COMMAND bash -c "xz -dc '${sheared_layer}/layer.qsc.xz' > '${CMAKE_CURRENT_BINARY_DIR}/layer_steady.qsc' && \
'$<TARGET_FILE:quicksand>' run '${sheared_layer}/steady_shear.json' --from '${CMAKE_CURRENT_BINARY_DIR}/layer_steady.qsc' \
--reset shear --output '${CMAKE_CURRENT_BINARY_DIR}/examples/steady_shear' --overwrite \
--set /run/duration=2e-4 --set /run/output/progress=none")
# Needs the optional peer data (README "Optional peer data"); not registered without it.
if(EXISTS "${QUICKSAND_SHARED_DIR}/peers/data/settled_10k_mu0.5.data.gz")
  add_test(NAME example.sheared_layer_preshear
           COMMAND bash -c "gunzip -c '${QUICKSAND_SHARED_DIR}/peers/data/settled_10k_mu0.5.data.gz' > '${CMAKE_CURRENT_BINARY_DIR}/bed10k.data' && \
'$<TARGET_FILE:quicksand>' run '${sheared_layer}/preshear.json' --output '${CMAKE_CURRENT_BINARY_DIR}/examples/preshear' --overwrite \
--set /run/duration=1e-4 --set /run/output/progress=none --set '/sources/0/file=${CMAKE_CURRENT_BINARY_DIR}/bed10k.data'")
endif()

# The shipped studies: their study files and every case of them pass the schemas (--dry-run
# checks each case file with its values and prints the plan, running nothing).
foreach(study IN ITEMS reduced full settling)
  add_test(NAME study.${study}_checks
           COMMAND quicksand study "${PROJECT_SOURCE_DIR}/docs/studies/${study}/study.json" --dry-run)
endforeach()

# docs/cases.md's and docs/studies.md's reference parts are generated from the schemas: they must match them.
add_test(NAME docs.reference_up_to_date
         COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/gen_docs.sh" --check "$<TARGET_FILE:quicksand>")
