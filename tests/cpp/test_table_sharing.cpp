// One L2e table per geometry per process (table_cache.h): instances of equal
// table inputs share one table, in one thread or many, and run bit for bit as
// an instance that built the table for itself; a table is freed when no
// instance uses it, or kept (bounded) while a TableKeeper exists.
#include <gtest/gtest.h>

#include <condition_variable>
#include <cstring>
#include <mutex>
#include <memory>
#include <thread>
#include <vector>

#include "beam_model.h"
#include "table_cache.h"

namespace tb {
namespace {

// MOTB-PFM-2 of docs/model.md#table-1, shortened: the extension and the mass
// both move, so every step interpolates the table at a new L2e and the mass
// crosses the joint.
Parameters moving_case() {
    Parameters p;
    p.L2e0 = 6.3;
    p.xP0 = 10.2;
    return p;
}

DriveInputs moving_inputs() {
    DriveInputs in;
    in.v_P = 1.5;
    in.v_B = 0.5;
    return in;
}

// The outputs after each 10 ms communication step over 0.5 s, and the final
// modal state, as raw doubles (compared bit for bit).
std::vector<double> run(BeamModel& m) {
    std::vector<double> trace;
    const DriveInputs in = moving_inputs();
    for (int k = 0; k < 50; ++k) {
        m.advance_from(0.01 * k, 0.01, in);
        const Outputs& o = m.outputs();
        trace.insert(trace.end(), {o.u_tip, o.v_tip, o.a_tip, o.u_static, o.u_dyn, o.u_P, o.x_P, o.L2e, o.f1,
                                   o.F_root, o.M_root, o.N_root, o.F_drive_P, o.F_drive_B});
    }
    const IntegratorState s = m.state();
    for (const Vec* v : {&s.nm.q, &s.nm.qd, &s.nm.qdd}) trace.insert(trace.end(), v->data(), v->data() + v->size());
    return trace;
}

// Holds each thread, its instance built, until all threads have built theirs:
// every instance is alive at once, so none can find its table freed.
class Barrier {
public:
    explicit Barrier(int count) : left_(count) {}
    void arrive_and_wait() {
        std::unique_lock<std::mutex> lock(m_);
        if (--left_ == 0) all_.notify_all();
        all_.wait(lock, [this] { return left_ == 0; });
    }

private:
    std::mutex m_;
    std::condition_variable all_;
    int left_;
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A run of an instance that built the table for itself: no other instance
// holds one, no keeper keeps one.
std::vector<double> run_with_own_table(const Parameters& p) {
    const std::size_t before = table_cache_stats().builds;
    BeamModel m(p, moving_inputs());
    EXPECT_EQ(table_cache_stats().builds, before + 1) << "the instance did not build its own table";
    return run(m);
}

TEST(TableSharing, SecondInstanceSharesTheTableAndRunsBitForBit) {
    const Parameters p = moving_case();
    const std::vector<double> own = run_with_own_table(p);
    EXPECT_EQ(table_cache_stats().alive, 0u) << "the table outlived its only instance";

    const std::size_t before = table_cache_stats().builds;
    BeamModel first(p, moving_inputs());
    BeamModel second(p, moving_inputs());
    EXPECT_EQ(table_cache_stats().builds, before + 1);
    EXPECT_EQ(table_cache_stats().alive, 1u);
    EXPECT_TRUE(same_bits(run(first), own));
    EXPECT_TRUE(same_bits(run(second), own));
}

// The table depends on the geometry, n_modes, the extension's range and the
// formulation (its step rows combine the matrices for it) only: an instance
// differing in anything else shares it; one differing in any of those does not.
TEST(TableSharing, KeyedOnEveryInputOfTheTable) {
    const Parameters p = moving_case();
    const std::size_t before = table_cache_stats().builds;
    BeamModel base(p, moving_inputs());
    std::vector<std::unique_ptr<BeamModel>> models;
    Parameters q = p;
    q.m_P = 250.0;
    q.dt = 1e-3;
    q.zeta = 0.02;
    q.g = 9.8;
    q.initial_state = InitialState::undeformed;
    q.L2e0 = 7.0;
    q.xP0 = 3.0;
    models.push_back(std::make_unique<BeamModel>(q, moving_inputs()));
    EXPECT_EQ(table_cache_stats().builds, before + 1) << "a parameter the table does not depend on split it";
    std::size_t expected = before + 1;
    const auto differs = [&](Parameters r, const char* what) {
        models.push_back(std::make_unique<BeamModel>(r, moving_inputs()));
        EXPECT_EQ(table_cache_stats().builds, ++expected) << what << " changed, yet the table was shared";
    };
    Parameters r = p;
    r.n_modes = 6;
    differs(r, "n_modes");
    r = p;
    r.formulation = Formulation::printed;
    differs(r, "formulation");
    for (double Parameters::*field : {&Parameters::L1, &Parameters::L2, &Parameters::rhoA1, &Parameters::rhoA2,
                                      &Parameters::EI1, &Parameters::EI2, &Parameters::L_max, &Parameters::L2e_min}) {
        r = p;
        r.*field *= 1.0 + 1e-15;  // one ulp or so: shared only when equal to the last bit
        if (field == &Parameters::L_max) r.L_max = 19.9;  // L2e_max = L_max - L1
        differs(r, "a geometry input");
    }
}

// Instances built at once in several threads, for the same geometry, build
// its table once and run as the instance with its own table did.
TEST(TableSharing, ParallelInstancesBuildTheTableOnce) {
    const Parameters p = moving_case();
    const std::vector<double> own = run_with_own_table(p);
    const std::size_t before = table_cache_stats().builds;
    constexpr int kThreads = 4;
    std::vector<std::vector<double>> traces(kThreads);
    std::vector<std::thread> threads;
    Barrier built(kThreads);
    for (int i = 0; i < kThreads; ++i)
        threads.emplace_back([&, i] {
            BeamModel m(p, moving_inputs());
            built.arrive_and_wait();
            traces[i] = run(m);
        });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(table_cache_stats().builds, before + 1);
    for (int i = 0; i < kThreads; ++i) EXPECT_TRUE(same_bits(traces[i], own)) << "thread " << i;
    EXPECT_EQ(table_cache_stats().alive, 0u);
}

// Two geometries in four threads each: each table built once, both freed.
TEST(TableSharing, ParallelInstancesOfTwoGeometries) {
    Parameters a = moving_case(), b = moving_case();
    b.EI2 = 3.0e7;
    const std::size_t before = table_cache_stats().builds;
    std::vector<std::thread> threads;
    std::vector<double> u(8);
    Barrier built(8);
    for (int i = 0; i < 8; ++i)
        threads.emplace_back([&, i] {
            BeamModel m(i % 2 ? b : a, moving_inputs());
            built.arrive_and_wait();
            m.advance(0.05, moving_inputs());
            u[i] = m.outputs().u_tip;
        });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(table_cache_stats().builds, before + 2);
    for (int i = 2; i < 8; ++i) EXPECT_EQ(u[i], u[i % 2]);
    EXPECT_NE(u[0], u[1]);
    EXPECT_EQ(table_cache_stats().alive, 0u);
}

// A keeper keeps the tables of released instances, so that the next instance
// of the geometry finds its table; kept tables are bounded in bytes and freed
// with the last keeper.
TEST(TableSharing, KeeperKeepsReleasedTablesBounded) {
    const Parameters p = moving_case();
    const std::size_t before = table_cache_stats().builds;
    {
        TableKeeper keeper;
        { BeamModel m(p, moving_inputs()); }
        EXPECT_EQ(table_cache_stats().alive, 1u);
        EXPECT_EQ(table_cache_stats().kept, 1u);
        { BeamModel m(p, moving_inputs()); }
        EXPECT_EQ(table_cache_stats().builds, before + 1) << "the kept table was built again";
        // More geometries than the bound holds: the least recently used go.
        for (int k = 1; k <= 8; ++k) {
            Parameters q = p;
            q.EI1 = 3.5e7 * (1.0 + 0.01 * k);
            { BeamModel m(q, moving_inputs()); }
            EXPECT_LE(table_cache_stats().kept_bytes, kKeptTableBytes);
        }
        EXPECT_EQ(table_cache_stats().builds, before + 9);
        EXPECT_LT(table_cache_stats().kept, 9u);
        EXPECT_EQ(table_cache_stats().alive, table_cache_stats().kept);
    }
    EXPECT_EQ(table_cache_stats().alive, 0u) << "the last keeper left tables behind";
    EXPECT_EQ(table_cache_stats().kept, 0u);
}

}  // namespace
}  // namespace tb
