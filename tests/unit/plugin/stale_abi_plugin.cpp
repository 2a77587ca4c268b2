// A BSDF plugin that claims an older core ABI (for the loader test).
#include "core/plugin/plugin.h"

extern "C" __attribute__((visibility("default"))) const lp::PluginDescriptor* lightpath_plugin_descriptor() {
  static const lp::PluginDescriptor d{lp::PluginAbiVersion + 100, "bsdf", "staleabi", "test plugin",
                                      [](const lp::Properties&) -> lp::ObjectPtr { return nullptr; }};
  return &d;
}
