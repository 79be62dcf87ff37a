# DDS types generated from the IDL files at build time into the build tree (never committed).
# One type per file. fastddsgen also generates every file an IDL file includes, so two commands for
# two files that include the same third one would write its files at the same time in a parallel
# build: one command generates all of them.
#
# With their type objects (-typeobject): every process registers them once (type_objects.cpp,
# register_type_objects()), so that `indisim echo` prints any topic by its IDL field names. They are
# not announced in discovery (docs/PROTOCOL.md, "Type information": Fast DDS 2.9 participants
# without type objects, the discovery server among them, crash on receiving one). fastddsgen also makes every constructor of a type register them again, a mutex and
# several map lookups in Fast DDS's TypeObjectFactory per constructed sample (and per entry of a
# sequence that grows); those calls are deleted from the generated constructors, so the hot path
# runs the same code as without type objects.
set(INDISIM_IDL_TYPES
  ActuatorCommand
  ActuatorCommands
  ComponentStatus
  ConfigBlock
  ControllerWriter
  LaneOrder
  LaneRequest
  LaneResult
  LaneState
  MeasurementFrame
  MeasurementFrames
  NamedValue
  RunControl
  RunFacts
  RunSummary
  ScheduledSwap
  Signal
  StepGrant
  SwapDecision
  SwapRequest
  TruthFrame
  TruthFrames
  WorkerOffer
)
set(generated_dir ${CMAKE_BINARY_DIR}/generated/idl)
file(MAKE_DIRECTORY ${generated_dir})
set(idl_files)
set(generated_sources)
set(outputs)
foreach(type ${INDISIM_IDL_TYPES})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl)
  list(APPEND outputs
    ${generated_dir}/${type}.cxx ${generated_dir}/${type}.h
    ${generated_dir}/${type}PubSubTypes.cxx ${generated_dir}/${type}PubSubTypes.h
    ${generated_dir}/${type}TypeObject.cxx ${generated_dir}/${type}TypeObject.h)
  list(APPEND generated_sources ${generated_dir}/${type}.cxx ${generated_dir}/${type}PubSubTypes.cxx
    ${generated_dir}/${type}TypeObject.cxx)
  list(APPEND constructors ${generated_dir}/${type}.cxx)
  string(APPEND register_includes "#include \"idl/${type}TypeObject.h\"\n")
  string(APPEND register_calls "  register${type}Types();\n")
endforeach()
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${FASTDDSGEN} -typeobject -replace -d ${generated_dir} ${idl_files}
  COMMAND sed -i -e "/^ *register[A-Za-z]*Types();$/d" ${constructors}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: ${INDISIM_IDL_TYPES}"
  VERBATIM)
configure_file(type_objects.cpp.in ${generated_dir}/type_objects.cpp @ONLY)

add_library(indisim_idl STATIC ${generated_sources} ${generated_dir}/type_objects.cpp)
# Generated code is not ours to fix: keep its warnings out of the build log.
target_compile_options(indisim_idl PRIVATE -w)
target_include_directories(indisim_idl SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(indisim_idl PUBLIC fastrtps fastcdr)
