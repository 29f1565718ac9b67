#include "envs/model_library.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <vector>

#include "common/data_path.h"
#include "common/error.h"

namespace codelevel {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read model file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct ModelDeleter {
  void operator()(const mjModel* m) const { mj_deleteModel(const_cast<mjModel*>(m)); }
};

// Compiles MJCF text through MuJoCo's virtual file system (no temporary files).
std::shared_ptr<const mjModel> compile_mjcf(const std::string& text, const std::string& label) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string fname = "model.xml";
  if (mj_makeEmptyFileVFS(&vfs, fname.c_str(), static_cast<int>(text.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError("cannot allocate MuJoCo VFS for '" + label + "'");
  }
  const int idx = mj_findFileVFS(&vfs, fname.c_str());
  std::copy(text.begin(), text.end(), static_cast<char*>(vfs.filedata[idx]));
  char err[1000] = {0};
  mjModel* m = mj_loadXML(fname.c_str(), &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  if (m == nullptr) throw InputError("model '" + label + "' does not compile: " + err);
  return std::shared_ptr<const mjModel>(m, ModelDeleter{});
}

std::string format_vec(const double* v, int n) {
  std::string out;
  char buf[40];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%s%.17g", i ? " " : "", v[i]);
    out += buf;
  }
  return out;
}

// Replaces each fromto capsule by the cylinder MuJoCo < 2.1.1 used for its inertia.
std::string cylinder_substitute(const std::string& mjcf) {
  static const std::regex capsule(R"(<geom([^>]*)type="capsule"([^>]*)/>)");
  static const std::regex fromto_re(R"#(fromto="([^"]*)")#");
  static const std::regex size_re(R"#(size="([^"]*)")#");
  std::string out;
  auto begin = std::sregex_iterator(mjcf.begin(), mjcf.end(), capsule);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    std::string tag = m.str();
    std::smatch f, s;
    if (!std::regex_search(tag, f, fromto_re) || !std::regex_search(tag, s, size_re)) {
      throw InputError("legacy inertia needs fromto and size on every capsule: " + tag);
    }
    double p[6];
    std::istringstream fs(f[1].str());
    for (double& x : p) fs >> x;
    double r = 0;
    std::istringstream(s[1].str()) >> r;
    double d[3] = {p[3] - p[0], p[4] - p[1], p[5] - p[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double q[6];
    for (int k = 0; k < 3; ++k) {
      const double u = d[k] / len;
      q[k] = p[k] - 0.5 * r * u;
      q[k + 3] = p[k + 3] + 0.5 * r * u;
    }
    tag = std::regex_replace(tag, fromto_re, "fromto=\"" + format_vec(q, 6) + "\"");
    tag = std::regex_replace(tag, std::regex(R"(type="capsule")"), "type=\"cylinder\"");
    out += mjcf.substr(last, m.position() - last) + tag;
    last = m.position() + m.length();
  }
  return out + mjcf.substr(last);
}

}  // namespace

std::string legacy_inertia_mjcf(const std::string& exact_mjcf) {
  auto sub = compile_mjcf(cylinder_substitute(exact_mjcf), "cylinder substitute");
  static const std::regex body_open(R"(<body\b[^>]*[^/]>)");
  std::string out;
  std::size_t last = 0;
  int body = 1;  // body 0 is the world; bodies compile in document (depth-first) order
  for (auto it = std::sregex_iterator(exact_mjcf.begin(), exact_mjcf.end(), body_open);
       it != std::sregex_iterator(); ++it, ++body) {
    if (body >= sub->nbody) throw InputError("legacy inertia: body count mismatch");
    const std::smatch& m = *it;
    out += exact_mjcf.substr(last, m.position() + m.length() - last);
    out += "<inertial pos=\"" + format_vec(sub->body_ipos + 3 * body, 3) + "\" quat=\"" +
           format_vec(sub->body_iquat + 4 * body, 4) + "\" mass=\"" +
           format_vec(sub->body_mass + body, 1) + "\" diaginertia=\"" +
           format_vec(sub->body_inertia + 3 * body, 3) + "\"/>";
    last = m.position() + m.length();
  }
  out += exact_mjcf.substr(last);
  const std::string from = R"(inertiafromgeom="true")";
  const auto pos = out.find(from);
  if (pos == std::string::npos) throw InputError("legacy inertia: model lacks inertiafromgeom");
  out.replace(pos, from.size(), R"(inertiafromgeom="false")");
  return out;
}

std::shared_ptr<const mjModel> load_task_model(const std::string& name, InertiaFlavor flavor) {
  static std::mutex mu;
  static std::map<std::pair<std::string, InertiaFlavor>, std::shared_ptr<const mjModel>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto key = std::make_pair(name, flavor);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const std::string path = data_path("envs/models/" + name + ".xml");
  std::string text = read_file(path);
  if (flavor == InertiaFlavor::kLegacy) text = legacy_inertia_mjcf(text);
  auto model = compile_mjcf(text, path);
  cache[key] = model;
  return model;
}

}  // namespace codelevel
