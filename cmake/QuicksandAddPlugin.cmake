# quicksand_embed_schemas(TARGET NAMESPACE SCHEMAS...): compiles the schema files into TARGET,
# readable there as NAMESPACE::schema("<family>/<name>").
set(_QUICKSAND_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/QuicksandEmbedSchemas.cmake")

function(quicksand_embed_schemas target namespace)
  set(schemas "")
  foreach(schema IN LISTS ARGN)
    get_filename_component(abs "${schema}" ABSOLUTE)
    list(APPEND schemas "${abs}")
  endforeach()
  string(REPLACE ";" "|" packed "${schemas}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded_schemas.cpp")
  add_custom_command(OUTPUT "${out}"
    COMMAND "${CMAKE_COMMAND}" "-DOUT=${out}" "-DNAMESPACE=${namespace}" "-DSCHEMAS=${packed}"
            -P "${_QUICKSAND_EMBED_SCRIPT}"
    DEPENDS ${schemas} "${_QUICKSAND_EMBED_SCRIPT}"
    COMMENT "Embedding JSON schemas into ${target}" VERBATIM)
  target_sources(${target} PRIVATE "${out}")
endfunction()

# quicksand_add_plugin(NAME SOURCES src... SCHEMAS schemas/<family>/<type>.schema.json...
#                      [LIBRARIES libs...] [NO_INSTALL])
# Builds the shared library libquicksand_NAME.so that the quicksand CLI loads at run time. The
# plugin reads its schemas with quicksand::plugin_schemas::schema("<family>/<type>") (declared in
# quicksand/plugin_schemas.hpp) and its version, PROJECT_VERSION, as QUICKSAND_PLUGIN_VERSION.
function(quicksand_add_plugin name)
  cmake_parse_arguments(QSP "NO_INSTALL" "" "SOURCES;SCHEMAS;LIBRARIES" ${ARGN})
  set(target "quicksand_plugin_${name}")
  add_library(${target} MODULE ${QSP_SOURCES})
  target_link_libraries(${target} PRIVATE Quicksand::core ${QSP_LIBRARIES})
  target_compile_definitions(${target} PRIVATE QUICKSAND_PLUGIN_VERSION="${PROJECT_VERSION}")
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME "quicksand_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    BUILD_RPATH "$ORIGIN/../.."
    INSTALL_RPATH "$ORIGIN/../..")
  quicksand_embed_schemas(${target} quicksand::plugin_schemas ${QSP_SCHEMAS})
  if(QSP_NO_INSTALL)
    return()
  endif()
  if(DEFINED QUICKSAND_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${QUICKSAND_PLUGIN_OUTPUT_DIR}")
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION "${QUICKSAND_PLUGIN_INSTALL_DIR}")
  foreach(schema IN LISTS QSP_SCHEMAS)
    get_filename_component(abs "${schema}" ABSOLUTE)
    get_filename_component(dir "${abs}" DIRECTORY)
    get_filename_component(family "${dir}" NAME)
    install(FILES "${abs}" DESTINATION "${QUICKSAND_SCHEMA_INSTALL_DIR}/${family}")
    if(DEFINED QUICKSAND_SCHEMA_OUTPUT_DIR)
      get_filename_component(file_name "${abs}" NAME)
      configure_file("${abs}" "${QUICKSAND_SCHEMA_OUTPUT_DIR}/${family}/${file_name}" COPYONLY)
    endif()
  endforeach()
endfunction()
