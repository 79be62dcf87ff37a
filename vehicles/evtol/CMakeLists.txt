target_sources(indisim_vehicles PRIVATE evtol_params.cpp)
