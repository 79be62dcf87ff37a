// A library registered for a plug-in ABI version other than this indisim's, as one built against
// another indisim's SDK would be; the loader must refuse it before it builds anything from it.
#include "controller/plugin.hpp"

extern "C" __attribute__((visibility("default"))) const indisim::controller::PluginRegistration*
indisim_controller_plugin() {
  static const indisim::controller::PluginRegistration registration{
      indisim::controller::kPluginAbiVersion + 1, nullptr};
  return &registration;
}
