# Built-in models are ordinary plugins, loaded at run time like third-party ones.
add_subdirectory(contact-hertz-mindlin)
add_subdirectory(controllers-basic)
add_subdirectory(coupling-grid)
add_subdirectory(drag-laws)
add_subdirectory(fluid-darcy)
add_subdirectory(fluid-vans)
add_subdirectory(io-text)
add_subdirectory(io-vtk)
add_subdirectory(none)
add_subdirectory(probes-basic)
add_subdirectory(shear-cell)
add_subdirectory(sources-basic)
add_subdirectory(template)

# Everything the tests need of the built-in plugins.
add_custom_target(quicksand_builtin_plugins)
add_dependencies(quicksand_builtin_plugins quicksand_plugin_contact_hertz_mindlin quicksand_plugin_controllers_basic quicksand_plugin_coupling_grid
                 quicksand_plugin_drag_laws quicksand_plugin_fluid_darcy quicksand_plugin_fluid_vans quicksand_plugin_io_text quicksand_plugin_io_vtk quicksand_plugin_none
                 quicksand_plugin_probes_basic quicksand_plugin_shear_cell quicksand_plugin_sources_basic quicksand_plugin_template)
