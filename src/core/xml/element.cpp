#include "core/xml/element.h"
#include "core/xml/numbers.h"
#include <cctype>

namespace lp::xml {

namespace {
bool isParameterChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string joinCounts(std::initializer_list<size_t> counts) {
  std::string s;
  size_t i = 0;
  for (size_t c : counts) {
    s += (i == 0 ? "" : (i + 1 == counts.size() ? " or " : ", ")) + std::to_string(c);
    ++i;
  }
  return s;
}
}  // namespace

SourceLocation Element::location() const {
  // pugixml reports the offset of the element's name; the '<' stands just before it.
  const std::ptrdiff_t offset = node_.offset_debug();
  return source_->at(offset > 0 ? offset - 1 : offset);
}

SourceLocation Element::attributeLocation(const char* name) const {
  const std::ptrdiff_t offset = node_.offset_debug();
  if (offset <= 0) return source_->at(offset);
  return source_->at(source_->attributeOffset(offset - 1, name));
}

SourceLocation Element::textLocation(pugi::xml_node text) const {
  // pugixml reports where the text's value starts, blanks and line breaks included; skip them in
  // the file itself (the parsed value has CR LF already turned into LF).
  std::ptrdiff_t offset = text.offset_debug();
  if (offset < 0) return location();
  const std::string& file = source_->text();
  while (std::size_t(offset) < file.size() && std::isspace(static_cast<unsigned char>(file[std::size_t(offset)]))) ++offset;
  return source_->at(offset);
}

std::string Element::describe() const {
  std::string s = "<" + tag();
  if (const auto n = node_.attribute("name")) s += " name=\"" + std::string(n.value()) + "\"";
  else if (const auto t = node_.attribute("type")) s += " type=\"" + std::string(t.value()) + "\"";
  return s + ">";
}

// Mitsuba 0.6 replaces $name by the value of the parameter `name` in every attribute. Names are
// letters, digits and underscores; a '$' not followed by one stays literal.
std::string Element::substitute(const char* attrName, const std::string& raw) const {
  if (raw.find('$') == std::string::npos) return raw;
  std::string out;
  for (size_t i = 0; i < raw.size();) {
    if (raw[i] != '$' || i + 1 >= raw.size() || !isParameterChar(raw[i + 1])) {
      out += raw[i++];
      continue;
    }
    size_t j = i + 1;
    while (j < raw.size() && isParameterChar(raw[j])) ++j;
    const std::string key = raw.substr(i + 1, j - i - 1);
    const auto it = parameters_->find(key);
    if (it == parameters_->end())
      failAt(attrName, "attribute " + std::string(attrName) + "=\"" + raw + "\" of " + describe() +
                           " uses the undefined parameter $" + key + " (define it with <default name=\"" + key +
                           "\" value=\"...\"/> or -D " + key + "=...)");
    // A value made of parameters made of parameters grows geometrically (ten uses a level is
    // 10^8 characters at eight levels): a cap far above any real value stops it early.
    constexpr size_t MaxSubstituted = size_t(1) << 20;
    if (out.size() + it->second.size() > MaxSubstituted)
      failAt(attrName, "attribute " + std::string(attrName) + " of " + describe() +
                           " grows beyond 1 MiB when its parameters are substituted");
    out += it->second;
    i = j;
  }
  return out;
}

std::string Element::attribute(const char* name) const {
  const auto a = node_.attribute(name);
  if (!a) fail(describe() + " needs the attribute " + name + "=\"...\"");
  return substitute(name, a.value());
}

std::string Element::attribute(const char* name, const std::string& fallback) const {
  const auto a = node_.attribute(name);
  return a ? substitute(name, a.value()) : fallback;
}

double Element::number(const char* name) const {
  const std::string text = attribute(name);
  const auto v = parseDouble(text);
  if (!v) failAt(name, "attribute " + std::string(name) + "=\"" + text + "\" of " + describe() + " is not a finite number");
  return *v;
}

double Element::number(const char* name, double fallback) const { return has(name) ? number(name) : fallback; }

int64_t Element::integer(const char* name) const {
  const std::string text = attribute(name);
  const auto v = parseInteger(text);
  if (!v) failAt(name, "attribute " + std::string(name) + "=\"" + text + "\" of " + describe() + " is not an integer");
  return *v;
}

std::vector<double> Element::numbers(const char* name, std::initializer_list<size_t> counts) const {
  const std::string text = attribute(name);
  const auto v = parseNumberList(text);
  if (!v) failAt(name, "attribute " + std::string(name) + "=\"" + text + "\" of " + describe() + " is not a list of finite numbers");
  for (size_t c : counts)
    if (v->size() == c) return *v;
  failAt(name, "attribute " + std::string(name) + "=\"" + text + "\" of " + describe() + " has " +
                   std::to_string(v->size()) + " numbers, expected " + joinCounts(counts));
}

Vec3 Element::vector3(const char* name) const {
  const auto v = numbers(name, {3});
  return Vec3(float(v[0]), float(v[1]), float(v[2]));
}

void Element::allowAttributes(std::initializer_list<const char*> allowed) const {
  for (const auto& a : node_.attributes()) {
    bool known = false;
    for (const char* name : allowed) known = known || std::string(a.name()) == name;
    if (known) continue;
    std::string list;
    for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
    failAt(a.name(), describe() + " has no attribute \"" + a.name() + "\"" +
                         (list.empty() ? std::string() : " (it takes: " + list + ")"));
  }
}

void Element::requireEmpty() const {
  for (const auto& c : node_.children()) {
    if (c.type() == pugi::node_element) child(c).fail(describe() + " cannot contain <" + c.name() + ">");
    if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) && !trim(c.value()).empty())
      throw LoadError(textLocation(c), describe() + " cannot contain text");
  }
}

std::vector<Element> Element::children() const {
  std::vector<Element> out;
  for (const auto& c : node_.children()) {
    if (c.type() == pugi::node_element) out.push_back(child(c));
    else if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) && !trim(c.value()).empty())
      throw LoadError(textLocation(c),
                      describe() + " contains text \"" + std::string(trim(c.value())) + "\", which means nothing in a scene file");
  }
  return out;
}

void Element::fail(const std::string& message) const { throw LoadError(location(), message); }

void Element::failAt(const char* attributeName, const std::string& message) const {
  throw LoadError(attributeLocation(attributeName), message);
}

}  // namespace lp::xml
