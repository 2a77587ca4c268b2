#include "outputs.h"
#include "core/xml/paths.h"
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace lp::app {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A path's identity for comparison: canonical where it exists (symlinks, "..", hard links are
// handled by the equivalence test below), otherwise made absolute and normal.
fs::path identity(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) return true;
  return identity(a) == identity(b);
}

void collectInputs(const XmlNode& node, std::set<std::string>& seen, std::vector<fs::path>& inputs) {
  auto add = [&](const fs::path& p) {
    const std::string key = identity(p).string();
    if (seen.insert(key).second) inputs.push_back(p);
  };
  if (!node.location.file.empty()) add(node.location.file);
  if (node.props.has("filename") && node.props.type("filename") == PropertyType::String)
    add(resolvePath(node.props, "filename", false));
  for (const XmlChild& c : node.children) collectInputs(*c.node, seen, inputs);
}

void checkWritable(const fs::path& file, const char* what) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw std::runtime_error(std::string("the ") + what + " output \"" + file.string() + "\" is a folder");
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec))
    throw std::runtime_error(std::string("the folder of the ") + what + " output \"" + file.string() +
                             "\" does not exist");
  if (::access(folder.c_str(), W_OK) != 0)
    throw std::runtime_error(std::string("the folder of the ") + what + " output \"" + file.string() +
                             "\" is not writable");
  if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0)
    throw std::runtime_error(std::string("the ") + what + " output \"" + file.string() + "\" is not writable");
}

}  // namespace

OutputPaths outputPathsFor(const std::string& scene, const std::string& output) {
  const std::string stem = fs::path(scene).stem().string();
  fs::path out;
  std::error_code ec;
  if (output.empty()) out = stem + ".exr";
  else if (output.back() == '/' || fs::is_directory(output, ec)) out = fs::path(output) / (stem + ".exr");
  else out = output;
  const std::string ext = lower(out.extension().string());
  if (ext == ".png" || ext.empty()) out.replace_extension(".exr");
  else if (ext != ".exr")
    throw std::runtime_error("-o " + output + ": lightpath writes OpenEXR (.exr) with a PNG beside it; \"" +
                             out.extension().string() + "\" is not an output it can write");
  OutputPaths p;
  p.exr = out.string();
  p.png = fs::path(out).replace_extension(".png").string();
  return p;
}

void checkOutputs(const OutputPaths& out, const XmlNode& root) {
  checkWritable(out.exr, "EXR");
  checkWritable(out.png, "PNG");
  std::set<std::string> seen;
  std::vector<fs::path> inputs;
  collectInputs(root, seen, inputs);
  for (const fs::path& input : inputs)
    for (const std::string& o : {out.exr, out.png})
      if (sameFile(o, input))
        throw std::runtime_error("the output \"" + o + "\" is a file the scene reads (" + input.string() +
                                 "); choose another with -o");
}

void checkDistinct(const std::vector<std::string>& scenes, const std::vector<OutputPaths>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (sameFile(outputs[i].exr, outputs[j].exr))
        throw std::runtime_error("\"" + scenes[j] + "\" and \"" + scenes[i] + "\" would both be written to \"" +
                                 outputs[i].exr + "\"; render them one at a time with -o");
}

}  // namespace lp::app
