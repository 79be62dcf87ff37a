# The seed 000 linear test system (config/scenarios/linear_siso.yaml) flown by this plug-in; the
# keys of the included controller block (K_x, G_hat, ...) are the plug-in's keys too. The library
# path is relative to this file.
include: ../../config/scenarios/linear_siso.yaml
name: linear_siso_plugin
controller:
  type: plugin
  library: build/libseed000_indi.so
