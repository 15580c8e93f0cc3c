# Built-in models are ordinary plugins, loaded at run time like third-party ones.
add_subdirectory(none)
add_subdirectory(sources-basic)
add_subdirectory(template)
