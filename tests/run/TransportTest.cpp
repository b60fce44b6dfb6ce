// Tests of run::Transport, its registry and its two scalars: what the shear and static-bed
// drivers rely on without asking which quantity they carry.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/LinearSpringDashpot.hpp"
#include "io/CaseDictionary.hpp"
#include "run/HeatTransport.hpp"
#include "run/LiquidTransport.hpp"
#include "run/Transport.hpp"
#include "run/TransportRegistry.hpp"
#include "setup/OrderedChain.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {
namespace {

constexpr double d = 1e-3;
constexpr double density = 1000.0;

/// A frozen chain of touching spheres, its neighbours listed (as StaticBedRun builds it).
solver::DemSolver frozenChain(std::size_t count, double timeStep = 1e-3) {
    auto chain = setup::OrderedChain::generate(count, d, density);
    const contact::LinearSpringDashpot contact(
        {.kn = 1.0, .restitution = 1.0, .stiffnessRatio = 1.0, .friction = 0.0});
    solver::DemSolver dem(std::move(chain.particles), core::LeesEdwardsBox(chain.boxLength, 0.0),
                          contact, {.timeStep = timeStep, .skin = 0.2 * d, .sortInterval = 0});
    dem.setFrozen(true);
    dem.step();
    return dem;
}

/// The geometry StaticBedRun gives a chain: ends held, the whole chain the region.
Transport::Geometry chainGeometry(const solver::DemSolver& dem, std::size_t count) {
    const double y0 = dem.particles().position()[0].y();
    const double y1 = dem.particles().position()[count - 1].y();
    return {.layers = boundary::FixedLayers(y0 + 0.5 * d, y1 - 0.5 * d, false),
            .region = {.yLow = y0 - 0.5 * d,
                       .yHigh = y1 + 0.5 * d,
                       .volume = static_cast<double>(count) * d * d * d},
            .layerDistance = y1 - y0,
            .profileBins = 3};
}

/// A made-up third scalar: what a new transported quantity has to write. It injects one unit
/// per step and holds what it got, so its books balance exactly.
class Tracer final : public Transport {
public:
    Quantity quantity() const override { return {"tracer", "1/(m^2 s)", "1/m"}; }
    std::string_view modelName() const override { return "counting"; }
    void afterStep(solver::DemSolver&) override {
        books_.injected += 1.0;
        held_ += 1.0;
    }
    TransportSample sample(const solver::DemSolver& dem) override {
        TransportSample t;
        t.qCond = Vec3(0.0, 2.0, 0.0);
        finishSample(t, dem, 4.0, 0.0);
        t.balanceRelError = balanceError(held_, 1.0);
        return t;
    }
    void describe(RunPlan& plan) const override { plan.add("tracerRate", 1.0, "1/step"); }
    double transferTime(const solver::DemSolver&) const override { return 2.0; }

private:
    void initialise(solver::DemSolver&) override {
        books_ = {.initial = 5.0};
        held_ = 5.0;
    }
    void addStock(nlohmann::json& books, const solver::DemSolver&) const override {
        books["held"] = held_;
    }
    void addModelSummary(nlohmann::json& summary) const override { summary["tracerModel"] = 1; }

    double held_ = 0.0;
};

TEST(TransportTest, ANewScalarGetsItsBooksSamplesAndSummaryFromTheBase) {
    auto dem = frozenChain(4);
    Tracer tracer;
    EXPECT_THROW(tracer.sample(dem), std::logic_error);  // no geometry before start()
    tracer.start(dem, chainGeometry(dem, 4));
    for (int s = 0; s < 3; ++s) tracer.afterStep(dem);
    const auto t = tracer.sample(dem);
    EXPECT_DOUBLE_EQ(t.qCondStar, 0.5);  // q_y / imposed scale
    EXPECT_EQ(t.qCondStarFitted, 0.0);   // a zero scale gives 0, not a division
    EXPECT_DOUBLE_EQ(t.Zc, 1.5);         // 3 contacts of 4 particles, counted twice
    EXPECT_EQ(t.balanceRelError, 0.0);
    EXPECT_FALSE(tracer.chainFlux(4.0).has_value());

    nlohmann::json summary;
    tracer.summarise(summary, dem);
    EXPECT_EQ(summary["tracer"]["initial"], 5.0);
    EXPECT_EQ(summary["tracer"]["injected"], 3.0);
    EXPECT_EQ(summary["tracer"]["removed"], 0.0);
    EXPECT_EQ(summary["tracer"]["held"], 8.0);
    EXPECT_TRUE(summary["tracer"].contains("maxRelError"));
    EXPECT_TRUE(summary.contains("tracerBalanceRelError"));
    EXPECT_EQ(summary["tracerModel"], 1);

    // A restart continues from the saved books.
    Tracer resumed;
    resumed.resume(chainGeometry(dem, 4), tracer.runningBooks());
    EXPECT_EQ(resumed.runningBooks().injected, 3.0);
}

TEST(TransportTest, BetweenLayersHoldsTheEndsAndAveragesBetween) {
    const auto g = Transport::Geometry::betweenLayers(10.0, 1.0, 7);
    EXPECT_EQ(g.region.yLow, 1.0);
    EXPECT_EQ(g.region.yHigh, 9.0);
    EXPECT_EQ(g.region.volume, 800.0);
    EXPECT_EQ(g.layerDistance, 8.0);
    EXPECT_EQ(g.profileBins, 7u);
}

TEST(TransportRegistryTest, ListsLiquidAndHeatWithTheirApplications) {
    const auto entries = TransportRegistry::entries();
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].name, "liquid");
    EXPECT_EQ(entries[0].modelKey, "liquid.model");
    EXPECT_EQ(entries[0].shearApplication, "shearFlowLiquid");
    EXPECT_EQ(TransportRegistry::find("heat").shearApplication, "shearFlowHeat");
    EXPECT_THROW(TransportRegistry::find("solute"), std::invalid_argument);
    EXPECT_EQ(TransportRegistry::modelList(entries[0]), "none, A, B1, B2 or C");
    EXPECT_EQ(TransportRegistry::modelList(TransportRegistry::find("heat"), false), "conduction");
}

TEST(TransportRegistryTest, ReadsEachScalarFromItsSection) {
    const auto dict = io::CaseDictionary::fromOverrides(
        {"liquid.model=C", "liquid.epsilon=1e-3", "liquid.referenceTime=2e-3",
         "liquid.fillingRate=0.5", "heat.model=conduction", "heat.conductivity=0.5"});
    const Transport::Context frozen{.shearRate = 0.0, .diameter = d, .density = density};
    const auto liquid = TransportRegistry::find("liquid").read(dict, frozen);
    EXPECT_EQ(liquid->quantity().name, "liquid");
    EXPECT_EQ(liquid->modelName(), "C");
    EXPECT_GT(liquid->referenceFilm(), 0.0);
    const auto dem = frozenChain(5);
    EXPECT_EQ(liquid->transferTime(dem), 2e-3);  // t_ref
    // Eq. 47: (1 − 1/N_p) c_f φ_mobile / 2.
    EXPECT_DOUBLE_EQ(*liquid->chainFlux(5.0), 0.8 * 0.5 * (1.0 - std::sqrt(3.0) / 2.0) / 2.0);

    const auto heat = TransportRegistry::find("heat").read(dict, frozen);
    EXPECT_EQ(heat->quantity().fluxUnit, "W/m^2");
    EXPECT_EQ(heat->modelName(), "conduction");
    EXPECT_GT(heat->transferTime(dem), 0.0);
    EXPECT_FALSE(heat->chainFlux(5.0).has_value());
    RunPlan plan;
    heat->describe(plan);
    EXPECT_EQ(plan.find("conductivity"), 0.5);
}

TEST(LiquidTransportTest, ModelAInAChainConservesLiquidAndReportsItsClosedForm) {
    const auto dict = io::CaseDictionary::fromOverrides(
        {"liquid.model=A", "liquid.epsilon=1e-3", "liquid.referenceTime=1e-3"});
    const auto liquid =
        LiquidTransport::read(dict, {.shearRate = 0.0, .diameter = d, .density = density});
    EXPECT_DOUBLE_EQ(*liquid->chainFlux(20.0), 0.95);  // Eq. 45
    auto dem = frozenChain(5, 1e-3 / 50.0);
    liquid->start(dem, chainGeometry(dem, 5));
    for (int s = 0; s < 100; ++s) {
        liquid->beforeStep(dem);
        dem.step();
        liquid->afterStep(dem);
    }
    const auto t = liquid->sample(dem);
    EXPECT_GT(t.qCondStar, 0.0);
    EXPECT_LT(t.balanceRelError, 1e-12);
    nlohmann::json summary;
    liquid->summarise(summary, dem);
    EXPECT_GT(summary["liquid"]["injected"].get<double>(), 0.0);
    EXPECT_TRUE(summary["liquid"].contains("films"));
    EXPECT_EQ(summary["referenceTime"], 1e-3);
    EXPECT_EQ(summary["Gamma"], 0.0);
}

}  // namespace
}  // namespace pendular::run
