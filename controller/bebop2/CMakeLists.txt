# The seed 001 Bebop 2's controller types (indi_ftc, lqr_relaxed_hover), their shared pieces (the
# position loop, the navigation state, the internal-dynamics analysis) and their list.
target_sources(indisim_controller PRIVATE
  bebop2_controllers.cpp
  indi_ftc.cpp
  internal_dynamics.cpp
  lqr_relaxed_hover.cpp
  navigation.cpp
  position_loop.cpp
)
