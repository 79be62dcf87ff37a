target_sources(indisim_plant PRIVATE evtol_model.cpp)
