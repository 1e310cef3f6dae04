// examples/docs/snippets_cpp.cpp - runs the C++ snippet of docs/integration.md.
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <vector>
#include <stdexcept>
#include <cstddef>
#include "columns.cpp"

int main(int argc, char **argv)
{
    test_init(argc, argv);
    const int nz = 10;
    segremix_params p = segremix_params_default(1.0, 0.05);
    std::vector<double> h(5, 1.0), phi(5 * nz, 0.5), ref(nz, 0.5), work(segremix_work_size(nz) / 8 + 1);
    step_columns(p, nz, h, 0.1, phi);
    segremix_step(&p, nz, 1.0, 0.1, ref.data(), nullptr, work.data());
    bool same = true;
    for (std::size_t i = 0; i < phi.size(); i++) same = same && phi[i] == ref[i % nz];
    CHECK(same, "columns.cpp steps each column as segremix_step does");
    h[2] = -1.0;
    bool thrown = false;
    try { step_columns(p, nz, h, 0.1, phi); } catch (const std::runtime_error &) { thrown = true; }
    CHECK(thrown, "columns.cpp throws on a bad depth");
    return test_summary(argv[0]);
}
