# The data files the executable reads at run time (common/data_files.hpp): copied at build time into
# <build>/share/indisim/ and installed into <prefix>/share/indisim/, so that bin/../share/indisim
# holds them in the build tree and in an installed tree. A script or profile the executable looks up
# with data_file() is listed here: <source path> <path below share/indisim>.
include(GNUInstallDirs)
set(INDISIM_DATA_FILES
  scripts/plot_batch.py              scripts/plot_batch.py
  scripts/plot_run.py                scripts/plot_run.py
  scripts/plot_stability.py          scripts/plot_stability.py
  config/sensors/bebop_onboard.yaml  sensors/bebop_onboard.yaml
  config/sensors/ideal.yaml          sensors/ideal.yaml
  config/sensors/mems_imu.yaml       sensors/mems_imu.yaml
  config/sensors/optitrack.yaml      sensors/optitrack.yaml
  config/sensors/optitrack_10hz.yaml sensors/optitrack_10hz.yaml
  config/sensors/phlab.yaml          sensors/phlab.yaml
)

set(indisim_data_outputs)
set(data_list ${INDISIM_DATA_FILES})
while(data_list)
  list(POP_FRONT data_list source relative)
  set(output ${CMAKE_BINARY_DIR}/share/indisim/${relative})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/${source} ${output}
    DEPENDS ${CMAKE_SOURCE_DIR}/${source}
    VERBATIM)
  list(APPEND indisim_data_outputs ${output})
  get_filename_component(folder ${relative} DIRECTORY)
  install(FILES ${source} DESTINATION ${CMAKE_INSTALL_DATADIR}/indisim/${folder})
endwhile()
add_custom_target(indisim_data ALL DEPENDS ${indisim_data_outputs})
