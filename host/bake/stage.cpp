#include "bake/stage.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <tuple>

#include "io/interruption.h"

namespace radbake::bake {
namespace {

// The keys of report.json that BakeReport writes itself: a stage's section must not take one.
constexpr std::array<std::string_view, 12> kReportKeys{"scene",  "surfaces",   "quality",       "form_factors",
                                                       "target", "solve",      "link",          "display",
                                                       "stages", "stages_ran", "stages_reused", "warnings"};

// Filled by the StageRegistration objects of the stage files during static initialisation, which
// finishes before main: read only after that, so unguarded.
std::vector<Stage>& registry() {
  static std::vector<Stage> stages;
  return stages;
}

bool before(const Stage& a, const Stage& b) { return std::tie(a.phase, a.order) < std::tie(b.phase, b.order); }

}  // namespace

StageRegistration::StageRegistration(const Stage& stage) {
  std::vector<Stage>& stages = registry();
  stages.insert(std::upper_bound(stages.begin(), stages.end(), stage, before), stage);
}

void check_stages(const std::vector<Stage>& stages) {
  for (std::size_t i = 0; i < stages.size(); ++i)
    for (std::size_t k = i + 1; k < stages.size(); ++k) {
      const Stage &a = stages[i], &b = stages[k];
      if (a.name == b.name) throw std::logic_error("two bake stages are named " + std::string(a.name));
      if (a.phase == b.phase && a.order == b.order)
        throw std::logic_error("bake stages " + std::string(a.name) + " and " + std::string(b.name) + " share a place");
      if (!a.section.empty() && a.section == b.section)
        throw std::logic_error("bake stages " + std::string(a.name) + " and " + std::string(b.name) +
                               " write the same report section");
    }
  for (const Stage& s : stages) {
    if (s.name.empty()) throw std::logic_error("a bake stage has no name");
    if (!s.run) throw std::logic_error("bake stage " + std::string(s.name) + " has nothing to run");
    if (std::find(kReportKeys.begin(), kReportKeys.end(), s.section) != kReportKeys.end())
      throw std::logic_error("bake stage " + std::string(s.name) + "'s section \"" + std::string(s.section) +
                             "\" is one of report.json's own keys");
    if (s.phase != Phase::solve && (s.key || s.reuse))
      throw std::logic_error("bake stage " + std::string(s.name) + " keys or reuses outside the solve phase");
  }
}

const std::vector<Stage>& registered_stages() {
  static const bool checked = (check_stages(registry()), true);
  (void)checked;
  return registry();
}

std::vector<const Stage*> stages_of(Phase phase) {
  std::vector<const Stage*> of;
  for (const Stage& s : registered_stages())
    if (s.phase == phase) of.push_back(&s);
  return of;
}

std::function<void(double)> BakeContext::progress(const char* stage) const {
  return [this, stage](double fraction) {
    throw_if_interrupted();
    if (options.progress) options.progress(stage, fraction);
  };
}

}  // namespace radbake::bake
