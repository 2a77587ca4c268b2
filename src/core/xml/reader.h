// The walk over a scene document: versions, <default>s, ids and <ref>s, <include>s, object tags
// and their value children. One SceneReader reads one scene (with all the files it includes).
#pragma once
#include "core/xml/element.h"
#include "core/xml/xml.h"
#include <map>
#include <string>
#include <vector>

namespace lp::xml {

class SceneReader {
 public:
  explicit SceneReader(const Defines& defines) : parameters_(defines), fromCommandLine_(defines) {}

  XmlNodePtr read(const SourceText& source);

 private:
  // Parses `source`, checks that its root is a <scene> of a supported version, applies its
  // <default>s and reads its children into `scene`.
  void readDocument(const SourceText& source, XmlNode& scene);
  void readChildren(const Element& parent, XmlNode& node);
  XmlNodePtr readObject(const Element& element);
  void readDefault(const Element& element);
  void readRef(const Element& element, XmlNode& parent);
  void readAlias(const Element& element);
  void readInclude(const Element& element, XmlNode& parent);
  void registerId(const std::string& id, const XmlNodePtr& node, const Element& element);

  Defines parameters_;            // -D values, then <default>s that -D did not set
  const Defines fromCommandLine_;
  std::map<std::string, XmlNodePtr> objectsById_;
  std::map<std::string, SourceLocation> idLocations_;
  int objectDepth_ = 0;  // objects open in readObject: bounded, so that nesting cannot exhaust the stack
  std::vector<std::string> includeStack_;  // canonical paths of the files being read
  bool usesParameter(const std::string& name) const;
  std::vector<std::string> textsRead_;     // every file's text, to tell which -D names it uses
};

}  // namespace lp::xml
