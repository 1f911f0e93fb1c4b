// In-process contact laws (plugins/in_process_law.hpp), without Python: a law whose callables
// delegate to the loaded linear plugin must be that plugin to the bit, found by the registry
// before its directories, pass the conformance suite, and give back its slot when it goes.
#include "test_support.hpp"

#include "plugins/in_process_law.hpp"

#include <random>

namespace millsim::test {
namespace {

// The linear plugin's specs and functions behind in-process callables.
InProcessLaw delegating(const std::string& name) {
  const PluginHandle plugin = linear_law_plugin();
  const millsim_contact_law_api& api = *plugin->manifest().contact_law;
  InProcessLaw law;
  law.name = name;
  law.origin = "test";
  for (const millsim_param_spec& p : plugin->params())
    law.params.push_back({p.name, p.unit, p.doc, p.default_value, p.min_value, p.max_value, p.flags});
  for (size_t h = 0; h < api.n_history; ++h)
    law.history.push_back({api.history[h].name, api.history[h].unit, api.history[h].parity});
  law.prepared_size = api.prepared_size;
  law.prepare = [plugin, &api](const double* v, double* p) {
    char error[256] = {};
    return api.prepare(v, p, error, sizeof error) == 0 ? std::string() : std::string(error);
  };
  law.evaluate = [plugin, &api](const double* p, millsim_contact_batch& b) { api.evaluate(p, &b); };
  law.time_scales = [plugin, &api](const double* p, double m, double mt, double r, double v,
                                   double& t, double& dt) { api.time_scales(p, m, mt, r, v, &t, &dt); };
  return law;
}

// A batch of n contacts with random overlaps, rates, sliding and history.
void fill(ContactBatchBuffer& b, size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  b.history_width = 1;
  b.resize(n);
  for (size_t c = 0; c < n; ++c) {
    b.overlap[c] = 1e-4 * (1.5 + u(rng));
    b.overlap_rate[c] = u(rng);
    b.tangential_velocity[c] = u(rng);
    b.relative_spin[c] = 10.0 * u(rng);
    b.r_eff[c] = 0.01;
    b.m_eff[c] = 0.05 * (1.5 + u(rng));
    b.history[c] = 1e-5 * u(rng);
  }
}

TEST(InProcessLaw, IsTheDelegatedPluginToTheBitAndFoundBeforeDirectories) {
  register_in_process_law(delegating("delegating_linear"));
  const PluginHandle law = registry().load("delegating_linear", MILLSIM_KIND_CONTACT_LAW);
  EXPECT_TRUE(is_in_process(*law));
  EXPECT_FALSE(is_in_process(*linear_law_plugin()));
  EXPECT_EQ(law->path().string(), "<test>/delegating_linear");
  const std::vector<double> values = law_values(*law, {{"restitution", 0.3}, {"friction", 0.4}});
  const ContactModel in_process(law, values);
  const ContactModel plugin(linear_law_plugin(), values);
  ContactBatchBuffer a, b;
  fill(a, 200, 7);
  fill(b, 200, 7);
  auto va = a.view(1e-5), vb = b.view(1e-5);
  in_process.evaluate(va);
  plugin.evaluate(vb);
  EXPECT_EQ(a.force_normal, b.force_normal);
  EXPECT_EQ(a.force_tangential, b.force_tangential);
  EXPECT_EQ(a.work_friction_slip, b.work_friction_slip);
  EXPECT_EQ(a.history, b.history);
  std::vector<std::string> problems;
  bool listed = false;
  for (const PluginHandle& p : registry().discover(problems))
    listed = listed || p->name() == "delegating_linear";
  EXPECT_TRUE(listed);
  EXPECT_TRUE(unregister_in_process_law("delegating_linear"));
  EXPECT_THROW(registry().load("delegating_linear", MILLSIM_KIND_CONTACT_LAW), PluginError);
}

TEST(InProcessLaw, PassesTheConformanceSuiteAndIsRefusedIn3d) {
  const PluginHandle law = register_in_process_law(delegating("delegating_conformance"));
  for (const CheckResult& r : law_conformance(law))
    EXPECT_NE(r.status, CheckStatus::fail) << r.name << ": " << r.detail;
  try {
    require_contact_law_3d(*law);
    ADD_FAILURE() << "a 3D scene accepted an in-process law";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("in-process laws run 2D scenes only"), std::string::npos)
        << e.what();
  }
  unregister_in_process_law("delegating_conformance");
}

TEST(InProcessLaw, RefusesBadNamesAPluginsNameAndMissingCallables) {
  EXPECT_THROW(register_in_process_law(delegating("not-an-identifier")), PluginError);
  EXPECT_THROW(register_in_process_law(delegating("linear_spring_dashpot")), PluginError);
  InProcessLaw no_evaluate = delegating("no_evaluate");
  no_evaluate.evaluate = nullptr;
  EXPECT_THROW(register_in_process_law(std::move(no_evaluate)), PluginError);
  InProcessLaw bad_default = delegating("bad_default");
  bad_default.params[0].default_value = -1.0; // normal_stiffness > 0
  EXPECT_THROW(register_in_process_law(std::move(bad_default)), PluginError);
  EXPECT_TRUE(in_process_laws().empty());
}

TEST(InProcessLaw, SlotsAreHeldWhileAModelUsesTheLawAndFreedAfter) {
  std::vector<PluginHandle> held;
  for (size_t i = 0; i < max_in_process_laws; ++i) {
    held.push_back(register_in_process_law(delegating("law_" + std::to_string(i))));
    unregister_in_process_law("law_" + std::to_string(i)); // the handle still holds its slot
  }
  EXPECT_THROW(register_in_process_law(delegating("one_too_many")), PluginError);
  // A held law still evaluates through its own slot.
  const ContactModel model(held.back(), law_values(*held.back(), {}));
  ContactBatchBuffer b;
  fill(b, 3, 1);
  auto view = b.view(1e-5);
  model.evaluate(view);
  EXPECT_GT(b.force_normal[0] + b.force_normal[1] + b.force_normal[2], 0.0);
  held.clear(); // the model holds one slot now
  EXPECT_NO_THROW(register_in_process_law(delegating("one_too_many")));
  unregister_in_process_law("one_too_many");
}

} // namespace
} // namespace millsim::test
