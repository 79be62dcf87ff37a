# Control allocation strategies (seed 004 eqs. (12) and (20)): a pure library, no DDS, no vehicle.
add_library(indisim_allocation STATIC
  control_allocator.cpp
  pseudo_inverse_allocator.cpp
  wls_allocator.cpp
)
target_link_libraries(indisim_allocation PUBLIC Eigen3::Eigen)
