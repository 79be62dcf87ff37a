#include "controller/plugin_loader.hpp"

#include <dlfcn.h>

#include <map>
#include <mutex>

#include "controller/plugin.hpp"

namespace indisim::controller {

const RegisteredController& load_controller_plugin(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, RegisteredController> loaded;
  const std::lock_guard lock(mutex);
  if (const auto found = loaded.find(path); found != loaded.end()) return found->second;

  // RTLD_NOW: a symbol the plug-in needs and this executable lacks (headers of another indisim)
  // fails here, with its name, rather than at the first call in the middle of a run.
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) throw PluginError(std::string("cannot be loaded: ") + dlerror());
  using EntryPoint = const PluginRegistration* (*)();
  const auto entry = reinterpret_cast<EntryPoint>(dlsym(library, kPluginEntryPoint));
  if (entry == nullptr) {
    dlclose(library);
    throw PluginError(std::string("has no controller registration (no symbol ") +
                      kPluginEntryPoint + "; a plug-in declares INDISIM_CONTROLLER_PLUGIN)");
  }
  const PluginRegistration* registration = entry();
  if (registration->abi_version != kPluginAbiVersion) {
    const auto version = registration->abi_version;
    dlclose(library);
    throw PluginError("was built for controller plug-in ABI version " + std::to_string(version) +
                      ", this indisim has version " + std::to_string(kPluginAbiVersion) +
                      ": rebuild it against this indisim's SDK");
  }
  return loaded.emplace(path, registration->controller()).first->second;
}

}  // namespace indisim::controller
