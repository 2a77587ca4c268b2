// A typed parameter bag for one scene object. Getters mark keys as read, so the loader can
// report every key a plugin never looked at (Mitsuba 0.6 "unqueried attribute", here with
// file:line). A value of the wrong type is a LoadError that names the key and its location.
#pragma once
#include <cstdint>
#include "core/error.h"
#include "core/math/transform.h"
#include "core/math/vec.h"
#include "core/object.h"
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace lp {

enum class PropertyType { Bool, Integer, Float, String, Color, Point, Vector, Transform, Object };
const char* propertyTypeName(PropertyType type);

class Properties {
 public:
  Properties() = default;
  explicit Properties(std::string pluginType) : pluginType_(std::move(pluginType)) {}

  // The plugin name (the XML `type` attribute), the object's id, and where its tag stands.
  const std::string& pluginType() const { return pluginType_; }
  void setPluginType(const std::string& t) { pluginType_ = t; }
  const std::string& id() const { return id_; }
  void setId(const std::string& id) { id_ = id; }
  const SourceLocation& location() const { return location_; }
  void setLocation(const SourceLocation& loc) { location_ = loc; }

  // Setters. A key set twice keeps the last value (Mitsuba warns; so does the XML reader).
  void setBool(const std::string& name, bool v, const SourceLocation& loc = {});
  void setInt(const std::string& name, int64_t v, const SourceLocation& loc = {});
  void setFloat(const std::string& name, double v, const SourceLocation& loc = {});
  void setString(const std::string& name, const std::string& v, const SourceLocation& loc = {});
  void setColor(const std::string& name, const Spectrum& v, const SourceLocation& loc = {});
  void setPoint(const std::string& name, const Point3& v, const SourceLocation& loc = {});
  void setVector(const std::string& name, const Vec3& v, const SourceLocation& loc = {});
  void setTransform(const std::string& name, const Transform& v, const SourceLocation& loc = {});
  // Nested objects: named (<texture name="reflectance">) or, without a name, given a unique key.
  void setObject(const std::string& name, ObjectPtr v, const SourceLocation& loc = {});
  void addChild(ObjectPtr v, const SourceLocation& loc = {});

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  PropertyType type(const std::string& name) const;
  const SourceLocation& location(const std::string& name) const;

  // Getters without a default throw a LoadError when the key is missing.
  bool getBool(const std::string& name) const;
  bool getBool(const std::string& name, bool def) const;
  int64_t getInt(const std::string& name) const;
  int64_t getInt(const std::string& name, int64_t def) const;
  // The same, for parameters held in an int: a value outside [lo, hi] (by default, outside a
  // 32-bit int) is an error at its location, checked before it is narrowed.
  int getInt32(const std::string& name, int def, int64_t lo = INT32_MIN, int64_t hi = INT32_MAX) const;
  // Integers are accepted where floats are expected.
  float getFloat(const std::string& name) const;
  float getFloat(const std::string& name, float def) const;
  std::string getString(const std::string& name) const;
  std::string getString(const std::string& name, const std::string& def) const;
  // Colours; a float is accepted and becomes grey.
  Spectrum getColor(const std::string& name) const;
  Spectrum getColor(const std::string& name, const Spectrum& def) const;
  Point3 getPoint(const std::string& name) const;
  Point3 getPoint(const std::string& name, const Point3& def) const;
  Vec3 getVector(const std::string& name) const;
  Vec3 getVector(const std::string& name, const Vec3& def) const;
  Transform getTransform(const std::string& name) const;
  Transform getTransform(const std::string& name, const Transform& def) const;
  ObjectPtr getObject(const std::string& name) const;  // nullptr when absent

  // Typed access to a nested object; a LoadError when it exists with another kind.
  template <typename T>
  std::shared_ptr<T> getObjectAs(const std::string& name) const {
    ObjectPtr o = getObject(name);
    if (!o) return nullptr;
    auto t = std::dynamic_pointer_cast<T>(o);
    if (!t) throw LoadError(location(name), "\"" + name + "\" is a " + kindName(o->kind()) + ", which does not fit here");
    return t;
  }
  // All nested objects of one kind (named or not), in the order of the file; marks them read.
  std::vector<ObjectPtr> children(ObjectKind kind) const;

  // Marks a key as read without reading it (keys we ignore on purpose, e.g. `banner`).
  void markRead(const std::string& name) const;
  std::vector<std::string> unreadKeys() const;
  std::vector<std::string> keys() const;
  // A LoadError at the key's location: for range checks in plugin constructors.
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;
  // Human-readable dump of all keys and values.
  std::string toString() const;

 private:
  // Colours, points and vectors share the vec3 slot; the entry type tells them apart.
  using Value = std::variant<bool, int64_t, double, std::string, Vec3, Transform, ObjectPtr>;
  struct Entry {
    PropertyType type;
    Value value;
    SourceLocation location;
    size_t order = 0;
    mutable bool read = false;
  };
  void set(const std::string& name, PropertyType type, Value v, const SourceLocation& loc);
  const Entry* find(const std::string& name, PropertyType expected, bool acceptIntegerForFloat = false,
                    bool acceptFloatForColor = false) const;
  [[noreturn]] void missing(const std::string& name) const;

  std::string pluginType_, id_;
  SourceLocation location_;
  std::map<std::string, Entry> entries_;
  size_t nextOrder_ = 0;
  size_t unnamedCount_ = 0;
};

}  // namespace lp
