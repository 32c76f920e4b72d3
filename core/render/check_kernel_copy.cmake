# Run by the build on each kernel copy's object (CMakeLists.txt, RT_ISA_COPIES): the copy must
# have no start-up code. A dynamic initialiser in a hot source would run its AVX2 instructions
# when the program starts, on every CPU, before any dispatch (docs/dispatch.md).
execute_process(COMMAND ${OBJDUMP} -h ${OBJECT} OUTPUT_VARIABLE sections RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} -h ${OBJECT} failed")
endif()
if(sections MATCHES "\\.(init_array|preinit_array|ctors)")
  message(FATAL_ERROR "${OBJECT}: a hot source has a dynamic initialiser (a namespace-scope object "
    "built at start-up); make it constexpr or a function-local static, or move it out of RT_HOT_SOURCES")
endif()
