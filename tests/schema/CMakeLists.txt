# The editor case schema (`quicksand schema --dump`) checked with an independent validator:
# Debian's python3-jsonschema (installed by scripts/test.sh). Where it is missing the test fails
# and names the package; it is never skipped.
find_program(QUICKSAND_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME schema.dumped_schema_validates_shipped_cases
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/dumped_schema_test.py" "$<TARGET_FILE:quicksand>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(schema.dumped_schema_validates_shipped_cases PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
execute_process(COMMAND ${QUICKSAND_DEBIAN_PYTHON} -c "import jsonschema" RESULT_VARIABLE jsonschema_missing
                OUTPUT_QUIET ERROR_QUIET)
if(jsonschema_missing)
  message(WARNING "python3-jsonschema is not installed: schema.dumped_schema_validates_shipped_cases will fail "
                  "(apt-get install python3-jsonschema, or scripts/test.sh)")
endif()
