// One XML element seen through the scene reader's eyes: attribute values come back with
// $name parameters substituted, numbers are parsed strictly, and every error names the tag,
// the attribute and its file:line:col.
#pragma once
#include "core/xml/source.h"
#include "core/xml/xml.h"
#include <initializer_list>
#include <pugixml.hpp>
#include <string>
#include <vector>

namespace lp::xml {

class Element {
 public:
  Element(pugi::xml_node node, const SourceText& source, const Defines& parameters)
      : node_(node), source_(&source), parameters_(&parameters) {}

  std::string tag() const { return node_.name(); }
  pugi::xml_node node() const { return node_; }
  const SourceText& source() const { return *source_; }
  // The element's '<'.
  SourceLocation location() const;
  SourceLocation attributeLocation(const char* name) const;
  // The first character of a text child that is not white space (what an error about stray text
  // should point at, rather than the element that holds it).
  SourceLocation textLocation(pugi::xml_node text) const;
  // `<rgb name="albedo">`, for messages.
  std::string describe() const;

  bool has(const char* name) const { return bool(node_.attribute(name)); }
  // The attribute after $-substitution; a LoadError when it is missing.
  std::string attribute(const char* name) const;
  std::string attribute(const char* name, const std::string& fallback) const;
  // Strict numbers: the whole value must be one number ("1.5abc" and "" are errors).
  double number(const char* name) const;
  double number(const char* name, double fallback) const;
  int64_t integer(const char* name) const;
  // Numbers separated by commas and/or whitespace; the count must be one of `counts`.
  std::vector<double> numbers(const char* name, std::initializer_list<size_t> counts) const;
  Vec3 vector3(const char* name) const;

  // A LoadError for every attribute not in `allowed` (Mitsuba's schema rejects them too).
  void allowAttributes(std::initializer_list<const char*> allowed) const;
  // A LoadError when the element has child elements or non-blank text.
  void requireEmpty() const;

  std::vector<Element> children() const;
  Element child(pugi::xml_node node) const { return Element(node, *source_, *parameters_); }

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void failAt(const char* attributeName, const std::string& message) const;

 private:
  std::string substitute(const char* name, const std::string& raw) const;

  pugi::xml_node node_;
  const SourceText* source_;
  const Defines* parameters_;
};

}  // namespace lp::xml
