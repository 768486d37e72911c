// Palabos side of quicksand's LBM speed benchmark.
//
// D3Q19, fully periodic n^3 box, solid cells read from a sphere CSV
// (bench/geometry/random_spheres.py: header line, then x,y,z,d in lattice
// units, dx = 1).  Voxel rule, shared with quicksand: cell (i,j,k) is solid iff
// its centre (i+0.5, j+0.5, k+0.5) lies strictly inside a sphere or one of its
// periodic images.
//
// Dynamics: fluid cells  GuoExternalForceBGKdynamics<double, ForcedD3Q19Descriptor>
//           (BGK, second-order equilibrium, Guo forcing, omega = 1/tau = 1),
//           constant body force (0, 0, F) in every cell (default F = 1e-5);
//           solid cells  BounceBack<double, ForcedD3Q19Descriptor> (Palabos's
//           in-cell "full-way" bounce-back: populations are reversed in the
//           solid cell during collision).
//
// Prints one JSON line (rank 0) with the timing of the timed steps.
//
// Usage: plb_bench --csv FILE [--n 96] [--steps 200] [--warmup 20] [--force 1e-5]

#include "palabos3D.h"
#include "palabos3D.hh"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace plb;

typedef double T;
#define DESCRIPTOR descriptors::ForcedD3Q19Descriptor

namespace {

struct Sphere {
    double x, y, z, d;
};

[[noreturn]] void fail(std::string const& msg) {
    if (global::mpi().isMainProcessor()) {
        std::fprintf(stderr, "plb_bench: ERROR: %s\n", msg.c_str());
    }
    MPI_Abort(MPI_COMM_WORLD, 2);
    std::exit(2);
}

std::vector<Sphere> readSpheres(std::string const& path) {
    std::ifstream in(path.c_str());
    if (!in) fail("cannot open sphere CSV '" + path + "'");
    std::string line;
    if (!std::getline(in, line)) fail("empty sphere CSV '" + path + "'");
    if (line.find('x') == std::string::npos) fail("sphere CSV '" + path + "' lacks the x,y,z,d header");
    std::vector<Sphere> s;
    plint lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line == "\r") continue;
        for (char& c : line) if (c == ',') c = ' ';
        std::istringstream ls(line);
        Sphere sp;
        if (!(ls >> sp.x >> sp.y >> sp.z >> sp.d) || !(sp.d > 0)) {
            std::ostringstream m;
            m << "bad line " << lineNo << " in '" << path << "'";
            fail(m.str());
        }
        s.push_back(sp);
    }
    if (s.empty()) fail("no spheres in '" + path + "'");
    return s;
}

double cpuSeconds() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

inline plint wrap(plint i, plint n) { return ((i % n) + n) % n; }

// mask[(i*n + j)*n + k] = 1 iff cell (i,j,k) is solid.
std::vector<unsigned char> voxelize(std::vector<Sphere> const& spheres, plint n) {
    std::vector<unsigned char> mask((size_t)(n * n * n), 0);
    for (Sphere const& s : spheres) {
        double const r = 0.5 * s.d;
        double const r2 = r * r;
        if (s.d + 1 >= (double)n) fail("sphere diameter must be < n - 1");
        double const c[3] = {s.x, s.y, s.z};
        plint lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = (plint)std::floor(c[a] - r - 0.5);
            hi[a] = (plint)std::ceil(c[a] + r - 0.5);
        }
        for (plint i = lo[0]; i <= hi[0]; ++i) {
            double const dx = (i + 0.5) - c[0];
            for (plint j = lo[1]; j <= hi[1]; ++j) {
                double const dy = (j + 0.5) - c[1];
                for (plint k = lo[2]; k <= hi[2]; ++k) {
                    double const dz = (k + 0.5) - c[2];
                    if (dx * dx + dy * dy + dz * dz < r2) {
                        mask[(size_t)((wrap(i, n) * n + wrap(j, n)) * n + wrap(k, n))] = 1;
                    }
                }
            }
        }
    }
    return mask;
}

class SolidMask : public DomainFunctional3D {
public:
    SolidMask(std::shared_ptr<std::vector<unsigned char> const> mask, plint n) : mask_(mask), n_(n) {}
    // Palabos calls this for bulk *and* envelope cells, i.e. with absolute
    // coordinates outside [0, n); wrap them (the box is periodic).
    virtual bool operator()(plint iX, plint iY, plint iZ) const {
        return (*mask_)[(size_t)((wrap(iX, n_) * n_ + wrap(iY, n_)) * n_ + wrap(iZ, n_))] != 0;
    }
    virtual SolidMask* clone() const { return new SolidMask(*this); }

private:
    std::shared_ptr<std::vector<unsigned char> const> mask_;
    plint n_;
};

}  // namespace

int main(int argc, char* argv[]) {
    plbInit(&argc, &argv);

    std::string csv;
    plint n = 96, steps = 200, warmup = 20;
    T force = 1e-5;
    for (int a = 1; a < argc; ++a) {
        std::string k = argv[a];
        auto val = [&]() -> std::string {
            if (a + 1 >= argc) fail("missing value after " + k);
            return argv[++a];
        };
        if (k == "--csv") csv = val();
        else if (k == "--n") n = std::atol(val().c_str());
        else if (k == "--steps") steps = std::atol(val().c_str());
        else if (k == "--warmup") warmup = std::atol(val().c_str());
        else if (k == "--force") force = std::atof(val().c_str());
        else fail("unknown argument " + k +
                  " (usage: plb_bench --csv FILE [--n 96] [--steps 200] [--warmup 20] [--force 1e-5])");
    }
    if (csv.empty()) fail("--csv FILE is required");
    if (n < 4 || steps < 1 || warmup < 0) fail("need n >= 4, steps >= 1, warmup >= 0");

    T const omega = 1.0;  // tau = 1

    // Every rank reads and voxelizes the (small) geometry itself.
    std::vector<Sphere> spheres = readSpheres(csv);
    auto mask = std::make_shared<std::vector<unsigned char>>(voxelize(spheres, n));
    plint solidNodes = 0;
    for (unsigned char m : *mask) solidNodes += m;
    plint const allNodes = n * n * n;
    plint const fluidNodes = allNodes - solidNodes;
    if (fluidNodes <= 0) fail("geometry has no fluid cells");

    MultiBlockLattice3D<T, DESCRIPTOR> lattice(n, n, n, new GuoExternalForceBGKdynamics<T, DESCRIPTOR>(omega));
    lattice.periodicity().toggleAll(true);
    // Fictitious density 0 on solid cells, so that the lattice-wide density
    // sum is the fluid mass (checked below: the mask really was applied).
    defineDynamics(lattice, lattice.getBoundingBox(), new SolidMask(mask, n), new BounceBack<T, DESCRIPTOR>((T)0));
    setExternalVector(lattice, lattice.getBoundingBox(), DESCRIPTOR<T>::ExternalField::forceBeginsAt,
                      Array<T, 3>((T)0, (T)0, force));
    initializeAtEquilibrium(lattice, lattice.getBoundingBox(), (T)1, Array<T, 3>((T)0, (T)0, (T)0));
    lattice.initialize();

    for (plint s = 0; s < warmup; ++s) lattice.collideAndStream();

    global::mpi().barrier();
    double const t0 = MPI_Wtime();
    double const c0 = cpuSeconds();
    for (plint s = 0; s < steps; ++s) lattice.collideAndStream();
    double const c1 = cpuSeconds();
    global::mpi().barrier();
    double const seconds = MPI_Wtime() - t0;
    // CPU time this rank got during its timed loop over the wall time; the
    // minimum over ranks is ~1 on an idle machine and drops when another
    // process shares a core (the bench machine is shared): it flags
    // unreliable measurements.
    double cpuShare = (c1 - c0) / seconds, cpuShareMin = cpuShare;
    MPI_Allreduce(&cpuShare, &cpuShareMin, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);

    // Sanity: mean velocity over fluid cells (BounceBack reports u = 0, rho = 0).
    Box3D const all = lattice.getBoundingBox();
    T const sumRho = computeAverage(*computeDensity(lattice, all)) * (T)allNodes;
    T const meanUz = computeAverage(*computeVelocityComponent(lattice, all, 2)) * (T)allNodes / (T)fluidNodes;
    T const meanUx = computeAverage(*computeVelocityComponent(lattice, all, 0)) * (T)allNodes / (T)fluidNodes;
    T const meanUy = computeAverage(*computeVelocityComponent(lattice, all, 1)) * (T)allNodes / (T)fluidNodes;
    T const meanRho = sumRho / (T)fluidNodes;

    int const ranks = global::mpi().getSize();
    if (global::mpi().isMainProcessor()) {
        double const upd = (double)steps / seconds / 1e6;
        std::printf("{\"code\":\"palabos\",\"nx\":%ld,\"fluid_nodes\":%ld,\"steps\":%ld,\"seconds\":%.6f,"
                    "\"mlups_fluid\":%.4f,\"mlups_all\":%.4f,\"ranks\":%d,\"threads\":1,"
                    "\"warmup\":%ld,\"solid_fraction\":%.6f,\"dynamics\":\"GuoExternalForceBGKdynamics+BounceBack\","
                    "\"omega\":%g,\"force_z\":%g,\"mean_uz_fluid\":%.6e,\"mean_ux_fluid\":%.3e,"
                    "\"mean_uy_fluid\":%.3e,\"mean_rho_fluid\":%.9f,\"cpu_share_min\":%.3f}\n",
                    (long)n, (long)fluidNodes, (long)steps, seconds, (double)fluidNodes * upd,
                    (double)allNodes * upd, ranks, (long)warmup, (double)solidNodes / (double)allNodes,
                    (double)omega, (double)force, (double)meanUz, (double)meanUx, (double)meanUy,
                    (double)meanRho, cpuShareMin);
        std::fflush(stdout);
    }
    bool const sane = std::isfinite(meanUz) && std::isfinite(meanRho) && std::fabs(meanRho - 1) < 1e-3 &&
                      (force > 0 ? meanUz > 0 : force < 0 ? meanUz < 0 : true);
    if (!sane) {
        if (global::mpi().isMainProcessor()) {
            std::fprintf(stderr,
                         "plb_bench: ERROR: unphysical result (mean uz %g for force %g, mean rho %g)\n",
                         (double)meanUz, (double)force, (double)meanRho);
        }
        return 3;
    }
    return 0;
}
