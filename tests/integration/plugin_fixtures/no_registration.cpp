// A shared library that loads but is no controller plug-in: it lacks INDISIM_CONTROLLER_PLUGIN.
extern "C" int not_a_controller() {
  return 0;
}
