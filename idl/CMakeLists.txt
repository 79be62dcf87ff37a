# DDS types generated from the IDL files at build time into the build tree (never committed).
# One type per file. fastddsgen also generates every file an IDL file includes, so two commands for
# two files that include the same third one would write its files at the same time in a parallel
# build: one command generates all of them.
set(INDISIM_IDL_TYPES
  ActuatorCommand
  ActuatorCommands
  ComponentStatus
  ConfigBlock
  ControllerWriter
  LaneRequest
  LaneState
  MeasurementFrame
  MeasurementFrames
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
    ${generated_dir}/${type}PubSubTypes.cxx ${generated_dir}/${type}PubSubTypes.h)
  list(APPEND generated_sources ${generated_dir}/${type}.cxx ${generated_dir}/${type}PubSubTypes.cxx)
endforeach()
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${FASTDDSGEN} -replace -d ${generated_dir} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: ${INDISIM_IDL_TYPES}"
  VERBATIM)

add_library(indisim_idl STATIC ${generated_sources})
# Generated code is not ours to fix: keep its warnings out of the build log.
target_compile_options(indisim_idl PRIVATE -w)
target_include_directories(indisim_idl SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(indisim_idl PUBLIC fastrtps fastcdr)
