#include "coupling/block_state.hpp"

namespace emps {

std::vector<double> components(const Vec& v) { return {v.data(), v.data() + kDim}; }
#if EMPS_DIM == 3
std::vector<double> components(const Orientation& o) { return {o.w(), o.x(), o.y(), o.z()}; }
std::vector<double> spinComponents(const Spin& w) { return {w.x(), w.y(), w.z()}; }
#else
std::vector<double> components(const Orientation& o) { return {o}; }
std::vector<double> spinComponents(const Spin& w) { return {w}; }
#endif

namespace {
void put(nlohmann::json& row, const std::vector<double>& numbers) {
    for (double v : numbers) row.push_back(v);
}
// A single spin stands alone in 2D (a number) and as a list in 3D.
#if EMPS_DIM == 3
nlohmann::json spinJson(const Spin& w) { return spinComponents(w); }
Spin spinFrom(const nlohmann::json& w) { return {w[0].get<double>(), w[1].get<double>(), w[2].get<double>()}; }
#else
nlohmann::json spinJson(const Spin& w) { return w; }
Spin spinFrom(const nlohmann::json& w) { return w.get<double>(); }
#endif
// Reads the same back from row, from index k on (advanced).
struct Reader {
    const nlohmann::json& row;
    std::size_t k = 0;
    double number() { return row.at(k++).get<double>(); }
    Vec vec() {
        Vec v;
        for (int a = 0; a < kDim; ++a) v[a] = number();
        return v;
    }
    Orientation orientation() {
#if EMPS_DIM == 3
        const double w = number(), x = number(), y = number(), z = number();
        return {w, x, y, z};
#else
        return number();
#endif
    }
    Spin spin() {
#if EMPS_DIM == 3
        const double x = number(), y = number(), z = number();
        return {x, y, z};
#else
        return number();
#endif
    }
};

nlohmann::json toJson(const RigidState& s) {
    nlohmann::json row = nlohmann::json::array();
    put(row, components(Vec(s.center)));
#if EMPS_DIM == 3
    put(row, components(s.orientation));
#else
    put(row, components(s.angle));
#endif
    put(row, components(Vec(s.velocity)));
    put(row, spinComponents(s.angularVelocity));
    return row;
}

RigidState fromJson(const nlohmann::json& b) {
    Reader r{b};
    const Vec c = r.vec();
    const Orientation o = r.orientation();
    const Vec v = r.vec();
#if EMPS_DIM == 3
    return {c, o, v, r.spin()};
#else
    return {rigid::Vec2(c[0], c[kUp]), o, rigid::Vec2(v[0], v[kUp]), r.spin()};
#endif
}

nlohmann::json spins(const std::vector<Spin>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const Spin& w : v) out.push_back(spinJson(w));
    return out;
}
std::vector<Spin> spinsFrom(const nlohmann::json& j) {
    std::vector<Spin> out;
    for (const auto& w : j) out.push_back(spinFrom(w));
    return out;
}
nlohmann::json vecs(const std::vector<Vec>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const Vec& f : v) {
        nlohmann::json row = nlohmann::json::array();
        put(row, components(f));
        out.push_back(row);
    }
    return out;
}
std::vector<Vec> vecsFrom(const nlohmann::json& j) {
    std::vector<Vec> out;
    for (const auto& f : j) out.push_back(Reader{f}.vec());
    return out;
}
}  // namespace

nlohmann::json blocksToJson(const BlockCoupling::State& s) {
    nlohmann::json bodies = nlohmann::json::array(), history = nlohmann::json::array();
    for (const auto& b : s.bodies) bodies.push_back(toJson(b));
    for (const auto& h : s.history) {
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& r : h) {
            nlohmann::json row = {r.t};
            for (const auto& part : {components(r.center), components(r.angle), components(r.velocity),
                                     spinComponents(r.angularVelocity), components(r.force), spinComponents(r.torque)})
                put(row, part);
            row.insert(row.end(), {nlohmann::json(r.contact), numberOrNull(r.approach), numberOrNull(r.top)});
            rows.push_back(row);
        }
        history.push_back(rows);
    }
    return {{"bodies", bodies},  {"force", vecs(s.force)}, {"torque", spins(s.torque)},
            {"history", history}, {"applied_force", vecs(s.appliedForce)}, {"applied_torque", spins(s.appliedTorque)}};
}

BlockCoupling::State blocksFromJson(const nlohmann::json& j) {
    BlockCoupling::State s;
    for (const auto& b : j.at("bodies")) s.bodies.push_back(fromJson(b));
    s.force = vecsFrom(j.at("force"));
    s.torque = spinsFrom(j.at("torque"));
    if (j.contains("applied_force")) {
        s.appliedForce = vecsFrom(j.at("applied_force"));
        s.appliedTorque = spinsFrom(j.at("applied_torque"));
    }
    for (const auto& h : j.at("history")) {
        s.history.emplace_back();
        for (const auto& row : h) {
            Reader r{row};
            BlockSample b{r.number(), r.vec(), r.orientation(), r.vec(), r.spin(), r.vec(), r.spin(), false};
            b.contact = row.at(r.k++).get<bool>();
            // NaN (no water) is written as null; checkpoints before the velocities lack the last two.
            if (row.size() > r.k + 1) {
                if (row[r.k].is_number()) b.approach = row[r.k];
                if (row[r.k + 1].is_number()) b.top = row[r.k + 1];
            }
            s.history.back().push_back(b);
        }
    }
    return s;
}

}  // namespace emps
