#include "table1_spec.hpp"

#include "terranav/core/error.hpp"
#include "terranav/experiments/table1.hpp"

namespace terranav {
namespace table1 {

const std::vector<MapSpec>& mapSpecs() {
  static const std::vector<MapSpec> maps = {
      {"authors_1", "authors' map 1 (cone)", 1, "authors_map_1.yaml"},
      {"authors_2", "authors' map 2 (ramp)", 2, "authors_map_2.yaml"},
      {"authors_3", "authors' map 3 (pits)", 3, "authors_map_3.yaml"},
      {"cone", "procedural cone", 0, "cone.yaml"},
      {"ramp", "procedural ramp", 0, "ramp.yaml"},
      {"pits", "procedural pits", 0, "pits.yaml"}};
  return maps;
}

const std::vector<MethodSpec>& methodSpecs() {
  static const std::vector<MethodSpec> methods = {
      {"SR", "authors_sr.yaml", "sr", {0.85, 0.1, 0.1, 0.55}},
      {"ST", "authors_st.yaml", "trav", {0.05, 0.6, 0.1, 0.55}},
      {"SR+", "terranav_sr.yaml", "", {1.0, 0.55, 0.0, 0.55}},
      {"ST+", "terranav_st.yaml", "", {0.1, 0.3, 0.9, 0.55}}};
  return methods;
}

namespace {

// The entry of `specs` with this id; InputError naming the option and every valid id.
template <typename Spec>
const Spec& findSpec(const std::vector<Spec>& specs, const std::string& id, const char* option,
                     const char* what) {
  for (const Spec& s : specs)
    if (id == s.id) return s;
  std::string valid;
  for (const Spec& s : specs) valid += std::string(valid.empty() ? "" : ", ") + s.id;
  throwInputError("bench table1", option,
                  std::string("unknown ") + what + " id (valid: " + valid + ")", id);
}

}  // namespace

const MapSpec& findMap(const std::string& id) { return findSpec(mapSpecs(), id, "--maps", "map"); }

const MethodSpec& findMethod(const std::string& id) {
  return findSpec(methodSpecs(), id, "--methods", "method");
}

std::optional<PaperCell> paperTable1(int authors_index, const std::string& method) {
  // Columns: Map 1 ST, SR; Map 2 ST, SR; Map 3 ST, SR.
  static const PaperCell st[] = {{100, 11.36, 30.51}, {100, 11.02, 28.52}, {98, 10.92, 28.38}};
  static const PaperCell sr[] = {{100, 11.18, 29.98}, {100, 10.99, 28.05}, {98, 11.26, 31.49}};
  if (authors_index < 1 || authors_index > 3) return std::nullopt;
  if (method == "ST") return st[authors_index - 1];
  if (method == "SR") return sr[authors_index - 1];
  return std::nullopt;
}

}  // namespace table1

void Table1Options::validate() const {
  TERRANAV_REQUIRE(tasks >= 0, "bench table1", "--tasks", "must be zero (all) or positive",
                   toText(tasks));
  TERRANAV_REQUIRE(threads >= 0, "bench table1", "--threads",
                   "must be zero (all cores) or positive", toText(threads));
  TERRANAV_REQUIRE(!output_dir.empty(), "bench table1", "--output", "must not be empty", "");
  follow.validate("bench table1");
  TERRANAV_REQUIRE(reference == "line" || reference == "global", "bench table1", "--reference",
                   "must be line or global", reference);
  TERRANAV_REQUIRE(!replay_bullet || plant == PlantKind::kKinematic, "bench table1",
                   "--replay-bullet",
                   "replays the kinematic plant's runs; with --plant bullet the "
                   "runs are in Bullet already",
                   toString(plant));
  for (const std::string& m : maps) table1::findMap(m);
  for (const std::string& m : methods) table1::findMethod(m);
}

std::vector<std::string> table1MapIds() {
  std::vector<std::string> ids;
  for (const table1::MapSpec& m : table1::mapSpecs()) ids.emplace_back(m.id);
  return ids;
}

std::vector<std::string> table1MethodIds() {
  std::vector<std::string> ids;
  for (const table1::MethodSpec& m : table1::methodSpecs()) ids.emplace_back(m.id);
  return ids;
}

}  // namespace terranav
