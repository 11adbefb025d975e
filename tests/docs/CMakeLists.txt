# The documents the code cites are in doc/ and every doc/ reference resolves
# (check_references.py, python3 standard library): docs.references on the source tree,
# docs.references_selftest on a scratch tree with one fault of each kind planted.
find_program(VIZIR_PYTHON3 python3)
if(VIZIR_PYTHON3)
  add_test(NAME docs.references
           COMMAND ${VIZIR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_references.py ${PROJECT_SOURCE_DIR})
  add_test(NAME docs.references_selftest
           COMMAND ${VIZIR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_references.py --self-test)
  set_tests_properties(docs.references docs.references_selftest PROPERTIES LABELS docs)
endif()

vizir_use_test_fonts()
