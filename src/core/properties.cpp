#include "core/properties.h"
#include <algorithm>
#include <sstream>

namespace lp {

const char* propertyTypeName(PropertyType type) {
  switch (type) {
    case PropertyType::Bool: return "boolean";
    case PropertyType::Integer: return "integer";
    case PropertyType::Float: return "float";
    case PropertyType::String: return "string";
    case PropertyType::Color: return "color (rgb/srgb/spectrum)";
    case PropertyType::Point: return "point";
    case PropertyType::Vector: return "vector";
    case PropertyType::Transform: return "transform";
    case PropertyType::Object: return "object";
  }
  return "?";
}

void Properties::set(const std::string& name, PropertyType type, Value v, const SourceLocation& loc) {
  Entry e{type, std::move(v), loc.valid() ? loc : location_, nextOrder_++, false};
  entries_[name] = std::move(e);
}

void Properties::setBool(const std::string& n, bool v, const SourceLocation& l) { set(n, PropertyType::Bool, v, l); }
void Properties::setInt(const std::string& n, int64_t v, const SourceLocation& l) { set(n, PropertyType::Integer, v, l); }
void Properties::setFloat(const std::string& n, double v, const SourceLocation& l) { set(n, PropertyType::Float, v, l); }
void Properties::setString(const std::string& n, const std::string& v, const SourceLocation& l) {
  set(n, PropertyType::String, v, l);
}
void Properties::setColor(const std::string& n, const Spectrum& v, const SourceLocation& l) {
  set(n, PropertyType::Color, v, l);
}
void Properties::setPoint(const std::string& n, const Point3& v, const SourceLocation& l) { set(n, PropertyType::Point, v, l); }
void Properties::setVector(const std::string& n, const Vec3& v, const SourceLocation& l) { set(n, PropertyType::Vector, v, l); }
void Properties::setTransform(const std::string& n, const Transform& v, const SourceLocation& l) {
  set(n, PropertyType::Transform, v, l);
}
void Properties::setObject(const std::string& n, ObjectPtr v, const SourceLocation& l) {
  set(n, PropertyType::Object, std::move(v), l);
}
void Properties::addChild(ObjectPtr v, const SourceLocation& l) {
  setObject("_child" + std::to_string(unnamedCount_++), std::move(v), l);
}

PropertyType Properties::type(const std::string& name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) missing(name);
  return it->second.type;
}

const SourceLocation& Properties::location(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? location_ : it->second.location;
}

void Properties::missing(const std::string& name) const {
  throw LoadError(location_, (pluginType_.empty() ? std::string("object") : "\"" + pluginType_ + "\"") +
                                 " needs the parameter \"" + name + "\"");
}

void Properties::fail(const std::string& name, const std::string& message) const {
  throw LoadError(location(name), "\"" + name + "\": " + message);
}

const Properties::Entry* Properties::find(const std::string& name, PropertyType expected, bool intForFloat,
                                          bool floatForColor) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) return nullptr;
  const Entry& e = it->second;
  const bool ok = e.type == expected || (intForFloat && e.type == PropertyType::Integer) ||
                  (floatForColor && (e.type == PropertyType::Float || e.type == PropertyType::Integer));
  if (!ok)
    throw LoadError(e.location, "parameter \"" + name + "\" of \"" + pluginType_ + "\" must be a " +
                                    propertyTypeName(expected) + ", not a " + propertyTypeName(e.type));
  e.read = true;
  return &e;
}

bool Properties::getBool(const std::string& n) const {
  if (auto e = find(n, PropertyType::Bool)) return std::get<bool>(e->value);
  missing(n);
}
bool Properties::getBool(const std::string& n, bool def) const {
  auto e = find(n, PropertyType::Bool);
  return e ? std::get<bool>(e->value) : def;
}
int64_t Properties::getInt(const std::string& n) const {
  if (auto e = find(n, PropertyType::Integer)) return std::get<int64_t>(e->value);
  missing(n);
}
int64_t Properties::getInt(const std::string& n, int64_t def) const {
  auto e = find(n, PropertyType::Integer);
  return e ? std::get<int64_t>(e->value) : def;
}

int Properties::getInt32(const std::string& n, int def, int64_t lo, int64_t hi) const {
  const int64_t v = getInt(n, def);
  lo = std::max<int64_t>(lo, INT32_MIN);
  hi = std::min<int64_t>(hi, INT32_MAX);
  if (v < lo || v > hi)
    fail(n, "is " + std::to_string(v) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return int(v);
}

namespace {
double numeric(const std::variant<bool, int64_t, double, std::string, Vec3, Transform, ObjectPtr>& v) {
  if (auto i = std::get_if<int64_t>(&v)) return double(*i);
  return std::get<double>(v);
}
}  // namespace

float Properties::getFloat(const std::string& n) const {
  if (auto e = find(n, PropertyType::Float, true)) return float(numeric(e->value));
  missing(n);
}
float Properties::getFloat(const std::string& n, float def) const {
  auto e = find(n, PropertyType::Float, true);
  return e ? float(numeric(e->value)) : def;
}
std::string Properties::getString(const std::string& n) const {
  if (auto e = find(n, PropertyType::String)) return std::get<std::string>(e->value);
  missing(n);
}
std::string Properties::getString(const std::string& n, const std::string& def) const {
  auto e = find(n, PropertyType::String);
  return e ? std::get<std::string>(e->value) : def;
}
Spectrum Properties::getColor(const std::string& n) const {
  if (auto e = find(n, PropertyType::Color, false, true))
    return e->type == PropertyType::Color ? std::get<Vec3>(e->value) : Spectrum(float(numeric(e->value)));
  missing(n);
}
Spectrum Properties::getColor(const std::string& n, const Spectrum& def) const {
  return has(n) ? getColor(n) : def;
}
Point3 Properties::getPoint(const std::string& n) const {
  if (auto e = find(n, PropertyType::Point)) return std::get<Vec3>(e->value);
  missing(n);
}
Point3 Properties::getPoint(const std::string& n, const Point3& def) const {
  auto e = find(n, PropertyType::Point);
  return e ? std::get<Vec3>(e->value) : def;
}
Vec3 Properties::getVector(const std::string& n) const {
  // Mitsuba accepts <point> and <vector> interchangeably for directions.
  auto it = entries_.find(n);
  if (it != entries_.end() && it->second.type == PropertyType::Point) return getPoint(n);
  if (auto e = find(n, PropertyType::Vector)) return std::get<Vec3>(e->value);
  missing(n);
}
Vec3 Properties::getVector(const std::string& n, const Vec3& def) const { return has(n) ? getVector(n) : def; }
Transform Properties::getTransform(const std::string& n) const {
  if (auto e = find(n, PropertyType::Transform)) return std::get<Transform>(e->value);
  missing(n);
}
Transform Properties::getTransform(const std::string& n, const Transform& def) const {
  auto e = find(n, PropertyType::Transform);
  return e ? std::get<Transform>(e->value) : def;
}
ObjectPtr Properties::getObject(const std::string& n) const {
  auto e = find(n, PropertyType::Object);
  return e ? std::get<ObjectPtr>(e->value) : nullptr;
}

std::vector<ObjectPtr> Properties::children(ObjectKind kind) const {
  std::vector<std::pair<size_t, ObjectPtr>> found;
  for (const auto& [name, e] : entries_) {
    if (e.type != PropertyType::Object) continue;
    const ObjectPtr& o = std::get<ObjectPtr>(e.value);
    if (o && o->kind() == kind) {
      e.read = true;
      found.emplace_back(e.order, o);
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ObjectPtr> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

void Properties::markRead(const std::string& name) const {
  auto it = entries_.find(name);
  if (it != entries_.end()) it->second.read = true;
}

std::vector<std::string> Properties::unreadKeys() const {
  std::vector<std::pair<size_t, std::string>> found;
  for (const auto& [name, e] : entries_)
    if (!e.read) found.emplace_back(e.order, name);
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

std::vector<std::string> Properties::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : entries_) out.push_back(kv.first);
  return out;
}

std::string Properties::toString() const {
  std::ostringstream os;
  os << pluginType_ << " {";
  bool first = true;
  for (const auto& [name, e] : entries_) {
    os << (first ? " " : ", ") << name << "=";
    first = false;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Vec3>) os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
          else if constexpr (std::is_same_v<T, Transform>) os << v.toString();
          else if constexpr (std::is_same_v<T, ObjectPtr>) os << (v ? kindName(v->kind()) : "null");
          else if constexpr (std::is_same_v<T, bool>) os << (v ? "true" : "false");
          else os << v;
        },
        e.value);
  }
  os << " }";
  return os.str();
}

}  // namespace lp
