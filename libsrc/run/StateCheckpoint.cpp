// Saving and restoring the state of a run in checkpoint/state.h5.
#include "run/StateCheckpoint.hpp"

#include <cstdint>

#include "io/InputError.hpp"

namespace pendular::run {

namespace {

template <class T, class F>
std::vector<T> field(const std::vector<neighbour::PairHistory>& h, F get) {
    std::vector<T> out(h.size());
    for (std::size_t k = 0; k < h.size(); ++k) out[k] = static_cast<T>(get(h[k]));
    return out;
}

}  // namespace

void StateCheckpoint::saveSolver(io::CheckpointWriter& w, const solver::DemSolver& dem) {
    const auto& p = dem.particles();
    w.putInt64s("particles/id", p.id());
    w.putDoubles("particles/radius", p.radius());
    w.putDoubles("particles/density", p.density());
    w.putVectors("particles/position", p.position());
    w.putVectors("particles/velocity", p.velocity());
    w.putVectors("particles/angularVelocity", p.angularVelocity());
    w.putVectors("particles/force", p.force());
    w.putVectors("particles/torque", p.torque());
    w.putDoubles("particles/liquid", p.liquid());
    w.putDoubles("particles/temperature", p.temperature());

    w.putDoubleAttribute("box/length", dem.box().length());
    w.putDoubleAttribute("box/offset", dem.box().offset());
    w.putDoubleAttribute("solver/time", dem.time());
    w.putInt64Attribute("solver/step", dem.stepCount());
    w.putDoubleAttribute("solver/interactionRange", dem.interactionRange());
    w.putInt64Attribute("solver/frozen", dem.frozenState().frozen ? 1 : 0);
    w.putInt64Attribute("solver/frozenForcesDone", dem.frozenState().forcesDone ? 1 : 0);
    w.putInt64Attribute("solver/statisticsRequested", dem.statisticsRequested() ? 1 : 0);
    const auto& st = dem.statistics();
    w.putDoubles("solver/virial", std::vector<double>(st.virial.data(), st.virial.data() + 9));
    w.putInt64Attribute("solver/contacts", static_cast<std::int64_t>(st.contacts));
    w.putDoubleAttribute("solver/maxOverlap", st.maxOverlap);
    if (dem.bridgeForces().active()) {  // absent without bridge forces (older checkpoints)
        w.putDoubleAttribute("solver/capillaryForce", st.capillaryForce);
        w.putInt64Attribute("solver/forceBridges", static_cast<std::int64_t>(st.forceBridges));
    }

    const auto s = dem.neighbours().exportState();
    w.putDoubleAttribute("neighbour/skin", s.skin);
    w.putUInt32s("neighbour/offsets", s.offsets);
    w.putUInt32s("neighbour/neighbours", s.neighbours);
    w.putInt64s("neighbour/ids", s.ids);
    w.putVectors("neighbour/x0", s.x0);
    w.putDoubleAttribute("neighbour/builtRange", s.builtRange);
    w.putDoubleAttribute("neighbour/builtCut", s.builtCut);
    w.putDoubleAttribute("neighbour/builtTime", s.builtTime);
    w.putInt64Attribute("neighbour/builds", static_cast<std::int64_t>(s.builds));
    const auto& h = s.history;
    std::vector<Vec3> spring(h.size());
    for (std::size_t k = 0; k < h.size(); ++k) spring[k] = h[k].springT;
    w.putVectors("neighbour/history/springT", spring);
    w.putDoubles("neighbour/history/bridgeVolume",
                 field<double>(h, [](const auto& x) { return x.bridgeVolume; }));
    w.putDoubles("neighbour/history/bridgeRatio",
                 field<double>(h, [](const auto& x) { return x.bridgeRatio; }));
    w.putDoubles("neighbour/history/rateI",
                 field<double>(h, [](const auto& x) { return x.rateI; }));
    w.putDoubles("neighbour/history/rateJ",
                 field<double>(h, [](const auto& x) { return x.rateJ; }));
    w.putUInt8s("neighbour/history/touched",
                field<std::uint8_t>(h, [](const auto& x) { return x.touched; }));
    w.putUInt8s("neighbour/history/transferContact",
                field<std::uint8_t>(h, [](const auto& x) { return x.transferContact; }));
    w.putUInt8s("neighbour/history/hasBridge",
                field<std::uint8_t>(h, [](const auto& x) { return x.hasBridge; }));
}

solver::DemSolver StateCheckpoint::loadSolver(const io::CheckpointFile& f,
                                              const contact::ContactModel& contact,
                                              double shearRate,
                                              const solver::DemSettings& settings) {
    const auto id = f.int64s("particles/id");
    const std::size_t n = id.size();
    const auto radius = f.doubles("particles/radius", n);
    const auto density = f.doubles("particles/density", n);
    const auto x = f.vectors("particles/position", n);
    core::Particles p;
    for (std::size_t i = 0; i < n; ++i) p.add(id[i], x[i], radius[i], density[i]);
    p.velocity() = f.vectors("particles/velocity", n);
    p.angularVelocity() = f.vectors("particles/angularVelocity", n);
    p.force() = f.vectors("particles/force", n);
    p.torque() = f.vectors("particles/torque", n);
    p.liquid() = f.doubles("particles/liquid", n);
    p.temperature() = f.doubles("particles/temperature", n);

    core::LeesEdwardsBox box(f.doubleAttribute("box/length"), shearRate);
    box.setOffset(f.doubleAttribute("box/offset"));

    neighbour::VerletList::State s;
    s.skin = f.doubleAttribute("neighbour/skin");
    if (s.skin != settings.skin)
        throw io::InputError("checkpoint: written with neighbour skin " + std::to_string(s.skin) +
                             " m, the case asks for " + std::to_string(settings.skin) +
                             " m (run.neighbourSkin must not change on restart)");
    s.offsets = f.uint32s("neighbour/offsets");
    s.neighbours = f.uint32s("neighbour/neighbours");
    const std::size_t pairs = s.neighbours.size();
    s.ids = f.int64s("neighbour/ids");
    s.x0 = f.vectors("neighbour/x0");
    s.builtRange = f.doubleAttribute("neighbour/builtRange");
    s.builtCut = f.doubleAttribute("neighbour/builtCut");
    s.builtTime = f.doubleAttribute("neighbour/builtTime");
    s.builds = static_cast<std::size_t>(f.int64Attribute("neighbour/builds"));
    const auto spring = f.vectors("neighbour/history/springT", pairs);
    const auto vb = f.doubles("neighbour/history/bridgeVolume", pairs);
    const auto ratio = f.doubles("neighbour/history/bridgeRatio", pairs);
    const auto qi = f.doubles("neighbour/history/rateI", pairs);
    const auto qj = f.doubles("neighbour/history/rateJ", pairs);
    const auto touched = f.uint8s("neighbour/history/touched", pairs);
    const auto transfer = f.uint8s("neighbour/history/transferContact", pairs);
    const auto bridge = f.uint8s("neighbour/history/hasBridge", pairs);
    s.history.resize(pairs);
    for (std::size_t k = 0; k < pairs; ++k) {
        auto& h = s.history[k];
        h.springT = spring[k];
        h.bridgeVolume = vb[k];
        h.bridgeRatio = ratio[k];
        h.rateI = qi[k];
        h.rateJ = qj[k];
        h.touched = touched[k] != 0;
        h.transferContact = transfer[k] != 0;
        h.hasBridge = bridge[k] != 0;
    }

    solver::DemSolver dem(std::move(p), box, contact, settings);
    try {
        dem.neighbours().importState(std::move(s));
    } catch (const std::invalid_argument& e) {
        throw io::InputError(std::string("checkpoint: inconsistent neighbour list: ") + e.what());
    }
    dem.setTime(f.doubleAttribute("solver/time"));
    dem.setStepCount(f.int64Attribute("solver/step"));
    dem.setInteractionRange(f.doubleAttribute("solver/interactionRange"));
    dem.setFrozenState(
        {f.int64Attribute("solver/frozen") != 0, f.int64Attribute("solver/frozenForcesDone") != 0});
    solver::PairStatistics st;
    const auto virial = f.doubles("solver/virial", 9);
    for (int k = 0; k < 9; ++k) st.virial.data()[k] = virial[static_cast<std::size_t>(k)];
    st.contacts = static_cast<std::size_t>(f.int64Attribute("solver/contacts"));
    st.maxOverlap = f.doubleAttribute("solver/maxOverlap");
    if (f.hasAttribute("solver/capillaryForce")) {
        st.capillaryForce = f.doubleAttribute("solver/capillaryForce");
        st.forceBridges = static_cast<std::size_t>(f.int64Attribute("solver/forceBridges"));
    }
    dem.setStatistics(st);
    if (f.int64Attribute("solver/statisticsRequested") != 0) dem.requestStatistics();
    return dem;
}

void StateCheckpoint::saveAverages(io::CheckpointWriter& w,
                                   const std::map<std::string, measure::BlockAverage>& averages) {
    std::string keys;
    for (const auto& [key, a] : averages) {
        w.putDoubles("averages/" + key, a.samples());
        keys += (keys.empty() ? "" : ",") + key;
    }
    w.putStringAttribute("averageKeys", keys);
}

std::map<std::string, measure::BlockAverage> StateCheckpoint::loadAverages(
    const io::CheckpointFile& f) {
    std::map<std::string, measure::BlockAverage> out;
    const std::string keys = f.stringAttribute("averageKeys");
    std::size_t start = 0;
    while (start < keys.size()) {
        const std::size_t comma = std::min(keys.find(',', start), keys.size());
        const std::string key = keys.substr(start, comma - start);
        out[key].setSamples(f.doubles("averages/" + key));
        start = comma + 1;
    }
    return out;
}

void StateCheckpoint::saveBooks(io::CheckpointWriter& w, const std::string& kind,
                                const TransportBooks& b) {
    w.putDoubleAttribute("books/" + kind + "/initial", b.initial);
    w.putDoubleAttribute("books/" + kind + "/injected", b.injected);
    w.putDoubleAttribute("books/" + kind + "/removed", b.removed);
    w.putDoubleAttribute("books/" + kind + "/maxBalanceError", b.maxBalanceError);
}

TransportBooks StateCheckpoint::loadBooks(const io::CheckpointFile& f, const std::string& kind) {
    return {f.doubleAttribute("books/" + kind + "/initial"),
            f.doubleAttribute("books/" + kind + "/injected"),
            f.doubleAttribute("books/" + kind + "/removed"),
            f.doubleAttribute("books/" + kind + "/maxBalanceError")};
}

void StateCheckpoint::saveEnd(io::CheckpointWriter& w, const std::string& criterion,
                              double strain) {
    w.putStringAttribute("run/endCriterion", criterion);
    w.putDoubleAttribute("run/endStrain", strain);
}

std::optional<StateCheckpoint::End> StateCheckpoint::loadEnd(const io::CheckpointFile& f) {
    if (!f.hasAttribute("run/endCriterion")) return std::nullopt;
    return End{f.stringAttribute("run/endCriterion"), f.doubleAttribute("run/endStrain"),
               f.int64Attribute("solver/step")};
}

}  // namespace pendular::run
