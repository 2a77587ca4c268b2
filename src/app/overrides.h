// What the command line changes in a parsed scene before it is built: -i, switches such as
// --strategies, and the integrator a scene gets when it names none. The core builds exactly
// the tree it is given; these choices belong to the program that renders.
#pragma once
#include "core/xml/xml.h"
#include <string>

namespace lp::app {

// -i TYPE: replaces the type of the scene's integrator (keeping its parameters), or adds an
// integrator of that type. An empty type changes nothing.
void overrideIntegrator(XmlNode& root, const std::string& type);

// Sets the boolean parameter `name` to true on the scene's integrator (a command-line switch
// such as --strategies). An integrator that does not read it gets the usual unused-parameter
// warning. Throws LoadError when the scene names no integrator.
void setIntegratorSwitch(XmlNode& root, const std::string& name);

// -P name=value: sets one parameter of the scene's integrator, as if it were written in the
// scene's <integrator> element: "true"/"false" a boolean, an integer an integer, another number
// a float, anything else a string (the plugins' readers accept an integer where they read a
// float). Throws LoadError when the scene names no integrator.
void setIntegratorParameter(XmlNode& root, const std::string& name, const std::string& value);

// A scene without an integrator renders with `path` and maxDepth 2 (the equivalent of Mitsuba
// 0.6's default `direct`), with an info message; a scene with one is left as it is.
void addDefaultIntegrator(XmlNode& root);

}  // namespace lp::app
