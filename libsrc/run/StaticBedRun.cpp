// Frozen beds (ordered chain or random dense packing) with wet/dry or hot/cold ends: staticBed.
#include "run/StaticBedRun.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>

#include "contact/LinearSpringDashpot.hpp"
#include "run/CostModel.hpp"
#include "run/ResourceCheck.hpp"
#include "run/RunKeys.hpp"
#include "run/RunLoop.hpp"
#include "run/RunOutputs.hpp"
#include "run/RunSummary.hpp"
#include "run/SampleAverager.hpp"
#include "run/SeriesColumns.hpp"
#include "run/SeriesRecorder.hpp"
#include "run/TransportRegistry.hpp"
#include "setup/OrderedChain.hpp"
#include "setup/RandomPacking.hpp"
#include "solver/DemSolver.hpp"

namespace pendular::run {

using core::Range;

namespace {

/// The contact model of a frozen bed: it only decides who touches (δ > 0).
contact::LinearSpringDashpot frozenContact() {
    return contact::LinearSpringDashpot(
        {.kn = 1.0, .restitution = 1.0, .stiffnessRatio = 1.0, .friction = 0.0});
}

}  // namespace

StaticBedRun::StaticBedRun(const std::filesystem::path& caseDir, const io::CaseDictionary& dict)
    : caseDir_(caseDir), dict_(&dict) {
    bedType_ = dict.getWord("bed.type", "random", {"random", "chain"});
    chainLength_ = dict.getInt("bed.chainLength", 20, Range::atLeast(2));
    diameter_ = dict.getReal("particles.diameter", 1e-3, Range::positive());
    density_ = dict.getReal("particles.density", 1000.0, Range::positive());
    if (bedType_ == "random") {
        volumeFraction_ = dict.getReal("particles.volumeFraction", 0.64, Range::open(0.0, 0.7));
        boxLength_ = dict.getReal("particles.boxLength", 15.0, Range::atLeast(4.0));
    } else {
        volumeFraction_ = 0.0;
        boxLength_ = 0.0;
    }
    seed_ = dict.getInt("run.seed", 1, Range::nonNegative());
    threads_ = dict.getInt("run.threads", 1, Range::atLeast(1));
    stepsPerTransfer_ = dict.getReal("run.stepsPerTransferTime", 50.0, Range::atLeast(1.0));
    if (dict.contains("run.endTime")) endTime_ = dict.getReal("run.endTime", Range::positive());
    endTransferTimes_ = dict.getReal("run.endTransferTimes", 1000.0, Range::positive());
    if (endTime_ && dict.contains("run.endTransferTimes")) {
        dict.reject("run.endTransferTimes",
                    "is given together with run.endTime, which would overrule it; give only "
                    "one of the two");
    }
    if (dict.contains("run.averageFromTime"))
        averageFrom_ = dict.getReal("run.averageFromTime", Range::nonNegative());
    if (dict.contains("write.seriesInterval"))
        seriesInterval_ = dict.getReal("write.seriesInterval", Range::positive());
    progressInterval_ = dict.getReal("write.progressInterval", 10.0, Range::nonNegative());
    vtkInterval_ = dict.getReal("write.vtkInterval", 0.0, Range::nonNegative());
    bins_ = dict.getInt("write.profileBins", 15, Range::atLeast(3));

    // The bed carries the one quantity whose model the case names (other than none).
    const auto kinds = TransportRegistry::entries();
    // "liquid.model and heat.model" (joint = " and "), "liquid (A, B1, B2 or C) or heat
    // (conduction)": the quantities for messages.
    const auto listOf = [&](auto item, std::string_view joint) {
        std::string list;
        for (std::size_t k = 0; k < kinds.size(); ++k) {
            list += k == 0 ? "" : k + 1 == kinds.size() ? std::string(joint) : ", ";
            list += item(kinds[k]);
        }
        return list;
    };
    const auto keyOf = [](const TransportRegistry::Entry& k) { return std::string(k.modelKey); };
    bool anyGiven = false;
    for (const auto& k : kinds) anyGiven = anyGiven || dict.contains(keyOf(k));
    if (!anyGiven) {
        std::string alternatives;
        for (std::size_t k = 1; k < kinds.size(); ++k)
            alternatives += (k == 1 ? "or " : ", or ") + keyOf(kinds[k]);
        dict.require(keyOf(kinds[0]), alternatives + ": the model that moves " +
                                          listOf(
                                              [](const TransportRegistry::Entry& k) {
                                                  return std::string(k.name) + " (" +
                                                         TransportRegistry::modelList(k, false) +
                                                         ")";
                                              },
                                              " or ") +
                                          " through the bed");
    }
    const TransportRegistry::Entry* chosen = nullptr;
    int chosenCount = 0;
    std::string given;
    for (const auto& k : kinds) {
        const auto names = k.modelNames();
        const std::string name = dict.getWord(keyOf(k), names.front(), names);
        given += (given.empty() ? "" : ", ") + keyOf(k) + " = " + name;
        if (name != names.front()) {
            chosen = &k;
            ++chosenCount;
        }
    }
    if (chosenCount != 1)
        throw io::InputError("constant/transferProperties: staticBed needs exactly one of " +
                             listOf(keyOf, " and ") + " other than none (got " + given + ")");
    transport_ = chosen->read(dict, {.shearRate = 0.0, .diameter = diameter_, .density = density_});
    const std::string section(chosen->name);
    layerThickness_ = bedType_ == "random"
                          ? dict.getReal(section + ".layerThickness", 1.0,
                                         Range::open(0.0, 0.5 * std::max(boxLength_, 2.0) - 0.5))
                          : 0.0;
    // Coefficients of the models not chosen may stay in the case (sweeps switch models); the
    // other quantities' sections may hold only their model, none.
    std::map<std::string, std::string> otherSection;
    for (const auto& k : kinds)
        if (&k != chosen)
            otherSection[std::string(k.name)] =
                "this bed moves " + section + "; [" + std::string(k.name) + "] keys apply with " +
                keyOf(k) + " = " + TransportRegistry::modelList(k, false);
    dict.checkKeyTable();
    dict.checkAllUsed(otherSection);
    const double particles = bedType_ == "chain"
                                 ? static_cast<double>(chainLength_)
                                 : setup::RandomPacking::particleCount(volumeFraction_, boxLength_);
    ResourceCheck::checkParticles(dict, particles,
                                  bedType_ == "chain" ? "bed.chainLength" : "particles.boxLength");
    if (bedType_ == "random") {
        const double h = boxLength_;
        const double region = particles * std::max(0.0, h - 2.0 * layerThickness_) / h;
        if (static_cast<double>(bins_) > region) {
            dict.reject("write.profileBins",
                        "is more than the " + std::to_string(static_cast<long long>(region)) +
                            " particles of the averaging region (allowed: at most one bin per "
                            "particle of the region)");
        }
    }
    inputs_.emplace(dict);
}

void StaticBedRun::prepare() {
    if (bed_) return;
    const double d = diameter_;
    core::Particles particles;
    double h;
    std::optional<Transport::Geometry> geometry;
    if (bedType_ == "chain") {
        auto chain =
            setup::OrderedChain::generate(static_cast<std::size_t>(chainLength_), d, density_);
        h = chain.boxLength;
        const double y0 = chain.particles.position()[0].y();
        const double y1 = y0 + static_cast<double>(chainLength_ - 1) * chain.spacing;
        // The end particles are held; the whole chain is the region (docs/physics.md §8).
        geometry =
            Transport::Geometry{.layers = boundary::FixedLayers(y0 + 0.5 * d, y1 - 0.5 * d, false),
                                .region = {.yLow = y0 - 0.5 * d,
                                           .yHigh = y1 + 0.5 * d,
                                           .volume = static_cast<double>(chainLength_) * d * d * d},
                                .layerDistance = y1 - y0,
                                .profileBins = static_cast<std::size_t>(bins_)};
        particles = std::move(chain.particles);
        std::cout << "staticBed: chain of " << chainLength_ << " particles\n";
    } else {
        const setup::RandomPackingSettings ps{.volumeFraction = volumeFraction_,
                                              .diameter = d,
                                              .boxLengthInDiameters = boxLength_,
                                              .density = density_,
                                              .seed = static_cast<std::uint64_t>(seed_),
                                              .maxOverlapFraction = 0.05};
        std::cout << "staticBed: packing phi = " << volumeFraction_ << " ..." << std::flush;
        // A volume fraction this protocol cannot pack (above jamming, in a small box) is a
        // property of the input: refused naming it, before anything is written.
        setup::RandomPackingResult packing{};
        try {
            packing = setup::RandomPacking::generate(ps);
        } catch (const std::runtime_error& err) {
            std::cout << std::endl;
            dict_->reject("particles.volumeFraction",
                          std::string("cannot be packed as a frozen bed in this box: ") +
                              err.what() +
                              " (allowed: a volume fraction the packing reaches with overlaps "
                              "below 5 % of d_p; it jams near 0.64)");
        }
        h = packing.boxLength;
        std::cout << " N = " << packing.particles.size() << ", max overlap "
                  << packing.maxOverlap / d << " d_p\n";
        geometry = Transport::Geometry::betweenLayers(h, layerThickness_ * d,
                                                      static_cast<std::size_t>(bins_));
        particles = std::move(packing.particles);
    }
    const std::size_t n = particles.size();

    // The bed is frozen: the contact model only decides who touches (δ > 0).
    solver::DemSolver probe(particles, core::LeesEdwardsBox(h, 0.0), frozenContact(),
                            {.timeStep = 1.0, .skin = 0.2 * d, .sortInterval = 0});
    probe.setFrozen(true);
    probe.step();
    const double timeScale = transport_->transferTime(probe);
    const double dt = timeScale / stepsPerTransfer_;
    transport_->checkTimeStep(*dict_, dt);
    const double endTime = endTime_.value_or(endTransferTimes_ * timeScale);
    const double averageFrom = averageFrom_.value_or(0.8 * endTime);
    const double seriesInterval = seriesInterval_.value_or(endTime / 200.0);
    ResourceCheck::checkSteps(*dict_, endTime / dt,
                              endTime_ ? "run.endTime" : "run.endTransferTimes");
    const auto totalSteps = static_cast<long long>(std::ceil(endTime / dt - 1e-9));
    const auto seriesSteps = std::max(1LL, ResourceCheck::intervalSteps(seriesInterval, dt));
    const long long vtkSteps = ResourceCheck::intervalSteps(vtkInterval_, dt);
    // Outputs within the free disk space.
    const double rows = static_cast<double>(totalSteps) / static_cast<double>(seriesSteps) + 2.0;
    const auto columns =
        static_cast<double>(SeriesColumns::staticBed(transport_->quantity()).size());
    ResourceCheck::checkOutput(*dict_, caseDir_, rows * columns * ResourceCheck::bytesPerSeriesCell,
                               seriesInterval_
                                   ? "write.seriesInterval"
                                   : (endTime_ ? "run.endTime" : "run.endTransferTimes"),
                               "postProcessing/series.csv and series.h5");
    if (vtkSteps > 0) {
        const double frames = static_cast<double>(totalSteps) / static_cast<double>(vtkSteps) + 2.0;
        ResourceCheck::checkOutput(
            *dict_, caseDir_,
            frames * static_cast<double>(n) * ResourceCheck::bytesPerSnapshotParticle,
            "write.vtkInterval", "VTK snapshots");
    }
    bed_.emplace(Bed{.particles = probe.particles(),
                     .boxLength = h,
                     .geometry = *geometry,
                     .dt = dt,
                     .endTime = endTime,
                     .averageFrom = averageFrom,
                     .seriesInterval = seriesInterval,
                     .totalSteps = totalSteps,
                     .seriesSteps = seriesSteps,
                     .vtkSteps = vtkSteps});
}

RunPlan StaticBedRun::plan() {
    prepare();
    RunPlan p;
    p.application = "staticBed";
    p.model = std::string(transport_->modelName());
    const double n = static_cast<double>(bed_->particles.size());
    p.add("N", n, "", bedType_ == "chain" ? "chain" : "random packing");
    transport_->describe(p);
    p.add("dt", bed_->dt, "s", "transfer time / run.stepsPerTransferTime");
    p.add("endTime", bed_->endTime, "s");
    p.totalSteps = static_cast<double>(bed_->totalSteps);
    p.particleSteps = p.totalSteps * n;
    p.particleStepsPerSecond = CostModel::particleStepsPerSecond(
        bedType_ == "chain" ? 0.3 : volumeFraction_, p.model, static_cast<int>(threads_), true);
    return p;
}

void StaticBedRun::execute() {
    prepare();
    Bed& bed = *bed_;
    solver::DemSolver dem(std::move(bed.particles), core::LeesEdwardsBox(bed.boxLength, 0.0),
                          frozenContact(),
                          {.timeStep = bed.dt,
                           .skin = 0.2 * diameter_,
                           .sortInterval = 0,
                           .threads = static_cast<int>(threads_)});
    dem.setFrozen(true);
    Transport& transport = *transport_;
    transport.start(dem, bed.geometry);

    const auto series = SeriesColumns::staticBed(transport.quantity());
    RunOutputs out(caseDir_, series.columns());
    SeriesRecorder recorder(out, series, transport.referenceFilm());
    SampleAverager averager(
        SampleAverager::staticBed(), [](const RunSample& s) { return s.time; },
        bed.averageFrom - 1e-12 * bed.endTime);
    RunSummary summary(
        caseDir_ / "postProcessing" / "summary.json",
        {"staticBed", std::string(transport.modelName()), &*inputs_, threads_},
        [&](nlohmann::json& s, const solver::DemSolver& solver, const RunEnd&) {
            s.update({{"bed", bedType_},
                      {keys::phi, bedType_ == "random" ? volumeFraction_ : 0.0},
                      {keys::gammaStar, 0.0},
                      {keys::pcStar, 0.0},
                      {"dt", bed.dt},
                      {"endTime", solver.time()},
                      {"averageFromTime", bed.averageFrom}});
            transport.summarise(s, solver);
            // The closed forms of docs/physics.md §8 (Eqs. 45, 47), where the model has one.
            if (bedType_ == "chain")
                if (const auto theory = transport.chainFlux(static_cast<double>(chainLength_)))
                    s[keys::qcondStarTheory] = *theory;
        });
    RunLoop loop(
        {.totalSteps = bed.totalSteps, .seriesSteps = bed.seriesSteps, .vtkSteps = bed.vtkSteps},
        {.label = "time",
         .end = bed.endTime,
         .intervalSeconds = progressInterval_,
         .clock = [](const solver::DemSolver& s) { return s.time(); }},
        transport, [&](const solver::DemSolver& solver) {
            return RunSample{.time = solver.time(), .transport = transport.sample(solver)};
        });
    loop.add(recorder);
    loop.add(averager);
    loop.add(summary);
    const nlohmann::json written = loop.run(dem);

    auto& avg = averager.averages();
    std::cout << "staticBed (" << bedType_ << ", " << transport.modelName()
              << "): q*_cond = " << avg[keys::qcondStar].mean() << " ± "
              << avg[keys::qcondStar].error() << ", Z_c = " << avg[keys::Zc].mean()
              << ", Z_b = " << avg[keys::Zb].mean();
    if (written.contains(keys::qcondStarTheory))
        std::cout << " (closed form q* = " << written[keys::qcondStarTheory].get<double>() << ")";
    std::cout << "\nresults: " << (caseDir_ / "postProcessing").string()
              << "/{summary.json,series.csv}\n";
}

}  // namespace pendular::run
