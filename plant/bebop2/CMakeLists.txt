target_sources(indisim_plant PRIVATE bebop2_model.cpp)
