include(citation.cmake)
include(missile.cmake)
include(disturbances.cmake)
include(integrator.cmake)
