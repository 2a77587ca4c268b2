// Static registration of objects compiled into the core (shapes, emitters, sensors, films,
// filters, samplers, textures).
#pragma once
#include "core/plugin/plugin.h"

namespace lp {

struct BuiltinRegistrar {
  BuiltinRegistrar(ObjectKind kind, const char* name, const char* description,
                   ObjectPtr (*factory)(const Properties&)) {
    PluginRegistry::instance().registerBuiltin(kind, name, description, factory);
  }
};

}  // namespace lp

#define LP_CONCAT_INNER(a, b) a##b
#define LP_CONCAT(a, b) LP_CONCAT_INNER(a, b)
#define LP_REGISTER_BUILTIN(KIND, NAME, CLASS, DOC)                                                       \
  static ::lp::BuiltinRegistrar LP_CONCAT(lpBuiltinRegistrar_, __LINE__)(                            \
      ::lp::ObjectKind::KIND, NAME, DOC,                                                                \
      [](const ::lp::Properties& props) -> ::lp::ObjectPtr { return std::make_shared<CLASS>(props); })
