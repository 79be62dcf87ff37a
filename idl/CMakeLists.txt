# DDS types generated from the IDL files at build time into the build tree (never committed).
# The topic types. A batch type (TruthFrames) #includes the file of its entry type (TruthFrame.idl),
# which fastddsgen then generates along with it: that one command owns the entry's files too, so no
# two commands ever write the same file in a parallel build.
set(INDISIM_IDL_TYPES
  ActuatorCommands
  ComponentStatus
  LaneRequest
  LaneState
  MeasurementFrames
  RunControl
  RunSummary
  StepGrant
  SwapDecision
  SwapRequest
  TruthFrames
  WorkerOffer
)
set(generated_dir ${CMAKE_BINARY_DIR}/generated/idl)
file(MAKE_DIRECTORY ${generated_dir})
set(generated_sources)
foreach(type ${INDISIM_IDL_TYPES})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${type}.idl)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl})  # its includes may change
  file(STRINGS ${idl} include_lines REGEX "^#include \"[A-Za-z]+\\.idl\"")
  set(names ${type})
  set(depends ${idl})
  foreach(line ${include_lines})
    string(REGEX REPLACE "^#include \"([A-Za-z]+)\\.idl\".*" "\\1" included "${line}")
    list(APPEND names ${included})
    list(APPEND depends ${CMAKE_CURRENT_SOURCE_DIR}/${included}.idl)
  endforeach()
  set(outputs)
  foreach(name ${names})
    list(APPEND outputs
      ${generated_dir}/${name}.cxx ${generated_dir}/${name}.h
      ${generated_dir}/${name}PubSubTypes.cxx ${generated_dir}/${name}PubSubTypes.h)
    list(APPEND generated_sources ${generated_dir}/${name}.cxx ${generated_dir}/${name}PubSubTypes.cxx)
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -replace -d ${generated_dir} ${idl}
    DEPENDS ${depends}
    COMMENT "fastddsgen ${type}.idl"
    VERBATIM)
endforeach()

add_library(indisim_idl STATIC ${generated_sources})
# Generated code is not ours to fix: keep its warnings out of the build log.
target_compile_options(indisim_idl PRIVATE -w)
target_include_directories(indisim_idl SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(indisim_idl PUBLIC fastrtps fastcdr)
