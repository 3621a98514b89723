#pragma once
// Diagnostics of the drop-jet scene: time-averaged surface profile,
// discharges, tailwater depth, eddies of the mean flow, force on the step
// face, and whether (and since when) the flow is steady. What is averaged
// where comes from the scene's JetDiagnostics ([diagnostics] keys).
#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "diagnostics/eddies.hpp"
#include "diagnostics/metrics.hpp"
#include "fluid/open_channel.hpp"

namespace emps {

class DropJetDiagnostics {
public:
    DropJetDiagnostics(const Scene& scene, double endTime);
    bool samples(long step) const { return step % sampleEvery_ == 0; }
    // On a sampling step: readLoads right after the fluid step, sample after the open channel.
    void readLoads(const Solver& s);
    void sample(const Solver& s, const OpenChannel& oc);
    void atOutput(double t, std::map<std::string, Series>& series);
    // True once the flow is steady and the averaging window after it is full.
    bool done() const { return earlyStop_ && steadySince_ >= 0 && lastTime_ >= windowStart_ + window_ - 1e-9; }
    void finish(nlohmann::json& summary, std::vector<NamedArray>& arrays) const;
    // The running sums, for checkpoints.
    nlohmann::json state() const;
    void restore(const nlohmann::json& j);

private:
    // Every member that changes during a run, by name: one list serves
    // saving and restoring.
    template <class Self, class F>
    static void fields(Self& s, F&& f);
    void checkSteady(double t);
    std::array<double, 2> momentumFlux(const Particles& p, double xs) const;  // {pressure, rho u^2} parts

    const Scene& scene_;
    const Channel& ch_;
    const JetDiagnostics& spec_;
    double d_;
    double width_;  // the channel's extent in y (3D; 1 in 2D): the per-width quantities divide by it
    double volume_, window_, windowStart_, lastTime_ = 0;
    long sampleEvery_;
    bool earlyStop_;
    double steadyTol_;
    // Surface profile bins over the whole channel.
    double binX0_, binDx_;
    int nBins_;
    std::vector<double> binBed_;
    std::vector<double> depthSum_;  // in the averaging window
    long windowSamples_ = 0;
    std::vector<double> blockSum_, lastBlock_;  // the steadiness test's block means
    long blockSamples_ = 0;
    double blockStart_ = 0;
    int steadyBlocks_ = 0;
    double steadySince_ = -1;
    // Mean velocity grid.
    MeanGrid grid_;
    std::vector<double> gu_, gw_, gn_;
    // Discharges and forces.
    double qInSum_ = 0, tailSum_ = 0, faceSum_ = 0;
    int faceBins_ = 1;
    std::vector<double> faceSums_;  // the step face's load per height bin
    double othersSum_ = 0;  // the momentum balance (finish says how)
    std::array<double, 2> fluxUpSum_{}, fluxDownSum_{};
    double others_ = 0;             // this sample's streamwise load on the other solids between the sections
    double face_ = 0;               // this sample's load, and per height bin
    std::vector<double> faceBin_;
    long removedAtStart_ = -1, removedLast_ = 0;
    double qInOut_ = 0, tailOut_ = 0;  // since the last output
    long outSamples_ = 0;
    long removedAtOutput_ = 0;
    double lastOutputTime_ = 0;
};

}  // namespace emps
