// examples/cpp/host.cpp - a minimal C++11 host: RAII columns around the C API, errors as
// exceptions, a std::vector per column, and a sheared slab of columns stepped with the
// w from segremix_sigma_flux. Checks what it shows (tests/test.h summary line).
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <stdexcept>
#include <vector>
#include <string>
#include <cstdio>
#include <cfloat>
#include <cmath>
#include <algorithm>

namespace host {

struct segremix_error : std::runtime_error {
    int code;
    explicit segremix_error(int rc) : std::runtime_error(segremix_result_string(rc)), code(rc) {}
};

inline void check_rc(int rc)
{
    if (rc != SEGREMIX_OK) throw segremix_error(rc);
}

// One column: its layers and its own workspace (so columns may be stepped from threads).
class Column {
public:
    explicit Column(int nz, double phi0 = 0.5)
        : phi_(static_cast<size_t>(nz), phi0), work_(segremix_work_size(nz) / sizeof(double) + 1) {}
    int nz() const { return static_cast<int>(phi_.size()); }
    double &operator[](int k) { return phi_[static_cast<size_t>(k)]; }
    double operator[](int k) const { return phi_[static_cast<size_t>(k)]; }
    // Advance by dt; w empty for plug flow. Throws segremix_error (phi untouched).
    segremix_stats step(const segremix_params &p, double h, double dt, const std::vector<double> &w = std::vector<double>())
    {
        segremix_stats st;
        if (!w.empty() && w.size() != phi_.size() + 1) throw std::invalid_argument("w needs nz+1 values");
        check_rc(segremix_step_ex(&p, nz(), h, dt, phi_.data(), w.empty() ? nullptr : w.data(), work_.data(),
                                  work_.size() * sizeof(double), &st));
        return st;
    }
    double mean() const
    {
        double m = 0.0;
        check_rc(segremix_column_mean(nz(), phi_.data(), &m));
        return m;
    }
private:
    std::vector<double> phi_;
    std::vector<double> work_;
};

} // namespace host

int main(int argc, char **argv)
{
    test_init(argc, argv);
    const int nz = 40;
    segremix_params p = segremix_params_default(1.0, 0.05);

    // 1. plug flow: one column to its steady state, at nz and 2 nz
    double errs[2];
    host::Column c(nz, 0.4);
    for (int r = 0; r < 2; r++) {
        host::Column col(nz << r, 0.4);
        for (int n = 0; n < 800; n++) col.step(p, 1.0, 0.01);
        std::vector<double> ref(static_cast<size_t>(col.nz()));
        host::check_rc(segremix_steady_state(col.nz(), p.D / (p.S * 1.0), col.mean(), ref.data()));
        double err = 0.0;
        for (int k = 0; k < col.nz(); k++) err = std::max(err, std::fabs(col[k] - ref[static_cast<size_t>(k)]));
        std::printf("cpp_host: plug column at t = 8: mean %.15f, max |phi - phi_s| %.3e (nz %d, z0 %.2f)\n",
                    col.mean(), err, col.nz(), p.D / p.S);
        CHECK(std::fabs(col.mean() - 0.4) < 64 * DBL_EPSILON, "mean kept to round-off");
        errs[r] = err;
        if (r == 0) c = col;
    }
    // the discrete steady state converges to the exact layer averages
    CHECK(errs[1] < errs[0], "steady-state error falls from nz %d to %d (%.3e, %.3e)", nz, 2 * nz, errs[0], errs[1]);

    // 2. errors are exceptions and leave the column alone
    double before = c[3];
    bool thrown = false;
    try { c.step(p, -1.0, 0.01); } catch (const host::segremix_error &e) {
        thrown = e.code == SEGREMIX_ERR_DEPTH;
        std::printf("cpp_host: caught \"%s\"\n", e.what());
    }
    CHECK(thrown && c[3] == before, "a bad depth throws SEGREMIX_ERR_DEPTH and leaves phi untouched");

    // 3. a sheared slab: ten columns whose layer fluxes diverge (the flow thins downstream
    //    in every column at the same rate), w from the helper, content conserved
    std::vector<host::Column> slab(10, host::Column(nz, 0.5));
    std::vector<double> f(static_cast<size_t>(nz)), div(static_cast<size_t>(nz)), w(static_cast<size_t>(nz) + 1);
    host::check_rc(segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 0.3, nz, f.data()));
    double h = 1.0, dt = 0.01, G = 0.5, m0 = 0.0, m1 = 0.0;
    for (size_t i = 0; i < slab.size(); i++) m0 += h * slab[i].mean();
    for (int n = 0; n < 100; n++) {
        double hn = h - dt * G; // sum over layers of div = G
        for (int k = 0; k < nz; k++) div[static_cast<size_t>(k)] = G * f[static_cast<size_t>(k)] / nz;
        host::check_rc(segremix_sigma_flux(nz, div.data(), w.data()));
        // the host's layers lose volume in proportion to f: the content leaves with them,
        // so phi on the intermediate layers is unchanged and only the remap + segregation act
        double lost = 0.0;
        for (size_t i = 0; i < slab.size(); i++) {
            for (int k = 0; k < nz; k++) lost += dt * div[static_cast<size_t>(k)] * slab[i][k];
            slab[i].step(p, hn, dt, w);
        }
        m0 -= lost;
        h = hn;
    }
    for (size_t i = 0; i < slab.size(); i++) m1 += h * slab[i].mean();
    std::printf("cpp_host: sheared slab after 100 steps: depth %.3f, small-particle volume %.15f (expected %.15f)\n",
                h, m1, m0);
    /* 100 steps x 10 columns, each a few ulps of rounding */
    CHECK(std::fabs(m1 - m0) < 1e3 * DBL_EPSILON, "small-particle volume = initial - what left with the layers (%.1e)",
          std::fabs(m1 - m0));
    CHECK(slab[0][0] > 0.5 && slab[0][nz - 1] < 0.5, "the slab segregates: fines down, coarse up");
    return test_summary(argv[0]);
}
