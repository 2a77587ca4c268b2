#include "core/xml/reader.h"
#include "core/log.h"
#include "core/xml/values.h"
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>

namespace lp::xml {

namespace fs = std::filesystem;

namespace {
constexpr const char* UnsupportedTags[] = {"medium", "phase", "subsurface", "volume", "animation"};

bool isUnsupported(const std::string& tag) {
  return std::find_if(std::begin(UnsupportedTags), std::end(UnsupportedTags),
                      [&](const char* t) { return tag == t; }) != std::end(UnsupportedTags);
}

// Mitsuba 0.5 and 0.6 share one file format; other versions need an upgrade step.
void checkVersion(const Element& scene) {
  if (!scene.has("version"))
    scene.fail("<scene> needs a version attribute (lightpath reads Mitsuba 0.5.x and 0.6.x scenes)");
  const std::string version = scene.attribute("version");
  static const std::regex supported(R"(0\.[56](\.[0-9]+)?)");
  if (!std::regex_match(version, supported))
    scene.failAt("version", "scene version \"" + version + "\" is not supported (lightpath reads Mitsuba 0.5.x and 0.6.x scenes)");
}

std::string canonicalKey(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? path : p.string();
}

std::string knownTags() {
  return "scene, integrator, sensor, film, rfilter, sampler, shape, bsdf, texture, emitter, ref, include, "
         "default, alias, integer, float, boolean, string, rgb, srgb, spectrum, blackbody, point, vector, transform";
}
}  // namespace

XmlNodePtr SceneReader::read(const SourceText& source) {
  auto scene = std::make_shared<XmlNode>();
  includeStack_.push_back(canonicalKey(source.path()));
  readDocument(source, *scene);
  includeStack_.pop_back();
  // A -D the scene never uses is almost always a typo (-D sp=16): say so instead of ignoring it.
  for (const auto& [name, value] : fromCommandLine_)
    if (!usesParameter(name))
      logWarning(scene->location, "-D " + name + "=" + value + " is not used: no file of the scene refers to $" + name);
  return scene;
}

bool SceneReader::usesParameter(const std::string& name) const {
  const std::string needle = "$" + name;
  for (const std::string& text : textsRead_)
    for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
      const size_t end = at + needle.size();
      if (end == text.size() || !(std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) return true;
    }
  return false;
}

void SceneReader::readDocument(const SourceText& source, XmlNode& scene) {
  textsRead_.push_back(source.text());
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(source.text().data(), source.text().size());
  if (!parsed)
    throw LoadError(source.at(parsed.offset), std::string("malformed XML: ") + parsed.description());
  const Element root(doc.document_element(), source, parameters_);
  if (root.tag() != "scene")
    root.fail("the root element of a scene file must be <scene>, not <" + root.tag() + ">");
  root.allowAttributes({"version"});
  checkVersion(root);
  if (scene.tag.empty()) {  // the top file (not an include): the scene node takes its location
    scene.tag = "scene";
    scene.kind = ObjectKind::Scene;
    scene.location = root.location();
    scene.props.setLocation(scene.location);
  }
  readChildren(root, scene);
}

void SceneReader::readChildren(const Element& parent, XmlNode& node) {
  const std::vector<Element> children = parent.children();
  // <default>s first, so a parameter may be used above the line that declares it.
  if (node.kind == ObjectKind::Scene)
    for (const Element& c : children)
      if (c.tag() == "default") readDefault(c);
  for (const Element& c : children) {
    const std::string tag = c.tag();
    if (tag == "default") {
      if (node.kind != ObjectKind::Scene) c.fail("<default> may only appear directly inside <scene>");
    } else if (tag == "include") {
      readInclude(c, node);
    } else if (tag == "ref") {
      readRef(c, node);
    } else if (tag == "alias") {
      readAlias(c);
    } else if (isValueTag(tag)) {
      const std::string name = c.attribute("name");
      if (node.props.has(name))
        logWarning(c.location(), "\"" + name + "\" is set twice in " + parent.describe() + "; the last value wins");
      readValue(c, node.props);
    } else if (isUnsupported(tag)) {
      c.fail("<" + tag + "> is not supported by lightpath (no participating media or subsurface scattering)");
    } else if (tag == "scene") {
      c.fail("<scene> cannot be nested; use <include filename=\"...\"/> to combine scene files");
    } else if (kindFromTag(tag) != ObjectKind::Unknown) {
      XmlNodePtr child = readObject(c);
      node.children.push_back(XmlChild{c.attribute("name", ""), child, c.location()});
    } else {
      c.fail("unknown tag <" + tag + "> in " + parent.describe() + " (known tags: " + knownTags() + ")");
    }
  }
}

XmlNodePtr SceneReader::readObject(const Element& e) {
  // Real scenes nest objects a few levels deep (a bsdf in a twosided in a shape); far deeper
  // nesting is a hostile or broken file, refused before the recursion exhausts the stack.
  constexpr int MaxObjectDepth = 64;
  struct Depth {
    int& d;
    ~Depth() { --d; }
  } depth{++objectDepth_};
  if (objectDepth_ > MaxObjectDepth)
    e.fail(e.describe() + " is nested more than " + std::to_string(MaxObjectDepth) + " objects deep");
  e.allowAttributes({"type", "id", "name"});
  auto node = std::make_shared<XmlNode>();
  node->tag = e.tag();
  node->kind = kindFromTag(node->tag);
  node->type = e.attribute("type");
  if (node->type.empty()) e.failAt("type", e.describe() + " has an empty type");
  node->id = e.attribute("id", "");
  node->location = e.location();
  node->props.setPluginType(node->type);
  node->props.setId(node->id);
  node->props.setLocation(node->location);
  readChildren(e, *node);
  // Registered after the children, as Mitsuba does: an object cannot refer to itself.
  if (!node->id.empty()) registerId(node->id, node, e);
  return node;
}

void SceneReader::registerId(const std::string& id, const XmlNodePtr& node, const Element& e) {
  const auto previous = idLocations_.find(id);
  if (previous != idLocations_.end())
    e.failAt("id", "duplicate id \"" + id + "\" (first used at " + previous->second.str() + ")");
  objectsById_[id] = node;
  idLocations_[id] = e.attributeLocation("id");
}

void SceneReader::readDefault(const Element& e) {
  e.allowAttributes({"name", "value"});
  e.requireEmpty();
  const std::string name = e.attribute("name");
  if (name.empty()) e.failAt("name", "<default> has an empty name");
  const std::string value = e.attribute("value");
  // -D wins over <default>; among <default>s the first one counts, so included files cannot
  // change a parameter the including file already set.
  if (!fromCommandLine_.count(name) && !parameters_.count(name)) parameters_[name] = value;
}

void SceneReader::readRef(const Element& e, XmlNode& parent) {
  e.allowAttributes({"id", "name"});
  e.requireEmpty();
  const std::string id = e.attribute("id");
  const auto it = objectsById_.find(id);
  if (it == objectsById_.end())
    e.failAt("id", "no object with id \"" + id + "\" (objects must be declared before they are referenced)");
  parent.children.push_back(XmlChild{e.attribute("name", ""), it->second, e.location()});
}

// <alias id="existing" as="other"/>: a second id for the same object.
void SceneReader::readAlias(const Element& e) {
  e.allowAttributes({"id", "as"});
  e.requireEmpty();
  const std::string id = e.attribute("id"), as = e.attribute("as");
  const auto it = objectsById_.find(id);
  if (it == objectsById_.end()) e.failAt("id", "no object with id \"" + id + "\" to alias");
  const auto previous = idLocations_.find(as);
  if (previous != idLocations_.end())
    e.failAt("as", "duplicate id \"" + as + "\" (first used at " + previous->second.str() + ")");
  objectsById_[as] = it->second;
  idLocations_[as] = e.attributeLocation("as");
}

void SceneReader::readInclude(const Element& e, XmlNode& parent) {
  e.allowAttributes({"filename"});
  e.requireEmpty();
  if (parent.kind != ObjectKind::Scene) e.fail("<include> may only appear directly inside <scene>");
  const std::string filename = e.attribute("filename");
  if (filename.empty()) e.failAt("filename", "<include> has an empty filename");
  fs::path path(filename);
  if (path.is_relative()) path = fs::path(e.source().path()).parent_path() / path;
  const std::string resolved = path.lexically_normal().string();
  const std::string key = canonicalKey(resolved);
  if (std::find(includeStack_.begin(), includeStack_.end(), key) != includeStack_.end())
    e.failAt("filename", "include cycle: \"" + resolved + "\" is already being read");
  const SourceText included = SourceText::fromFile(resolved, e.attributeLocation("filename"));
  includeStack_.push_back(key);
  readDocument(included, parent);
  includeStack_.pop_back();
}

}  // namespace lp::xml
