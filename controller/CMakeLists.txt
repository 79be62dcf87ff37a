# Controllers: plain C++ and Eigen, no DDS. Each controller type implements controller.hpp and is
# registered in its vehicle folder's list (controller_registry.hpp); controller/indi/ holds the INDI
# pieces they share, controller/allocation/ the control allocation strategies, and controller/ itself
# the blocks any controller may use (first- and second-order low-pass filters, Riccati solver,
# attitude complementary filter).
add_library(indisim_controller STATIC
  complementary_filter.cpp
  controller_factory.cpp
  riccati.cpp
  second_order_low_pass.cpp
)
add_subdirectory(allocation)
target_link_libraries(indisim_controller PUBLIC indisim_common indisim_vehicles indisim_allocation)
indisim_add_vehicle_subdirectories()

add_subdirectory(node)
