# DDS types generated from the IDL files at build time into the build tree (never committed).
set(INDISIM_IDL_TYPES
  ActuatorCommand
  ComponentStatus
  LaneRequest
  LaneState
  MeasurementFrame
  RunControl
  RunSummary
  StepGrant
  SwapDecision
  SwapRequest
  TruthFrame
  WorkerOffer
)
set(generated_dir ${CMAKE_BINARY_DIR}/generated/idl)
file(MAKE_DIRECTORY ${generated_dir})
set(generated_sources)
foreach(type ${INDISIM_IDL_TYPES})
  set(outputs
    ${generated_dir}/${type}.cxx ${generated_dir}/${type}.h
    ${generated_dir}/${type}PubSubTypes.cxx ${generated_dir}/${type}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -replace -d ${generated_dir} ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl
    COMMENT "fastddsgen ${type}.idl"
    VERBATIM)
  list(APPEND generated_sources ${generated_dir}/${type}.cxx ${generated_dir}/${type}PubSubTypes.cxx)
endforeach()

add_library(indisim_idl STATIC ${generated_sources})
# Generated code is not ours to fix: keep its warnings out of the build log.
target_compile_options(indisim_idl PRIVATE -w)
target_include_directories(indisim_idl SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(indisim_idl PUBLIC fastrtps fastcdr)
