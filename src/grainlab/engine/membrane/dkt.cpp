// The Discrete Kirchhoff Triangle's stiffness (dkt.hpp).

#include "grainlab/engine/membrane/dkt.hpp"

namespace grainlab::engine {

namespace {
/// Per edge k (2–3, 3–1, 1–2, Batoz's 4, 5, 6) the coefficients that carry the corner values
/// to the edge's midpoint through the Kirchhoff condition.
struct EdgeTerms {
    double a[3], b[3], c[3], d[3], e[3];
};

EdgeTerms edge_terms(const double x[3], const double y[3]) {
    static constexpr int from[3] = {1, 2, 0}, to[3] = {2, 0, 1};
    EdgeTerms t;
    for (int k = 0; k < 3; ++k) {
        const double xij = x[from[k]] - x[to[k]], yij = y[from[k]] - y[to[k]];
        const double l2 = xij * xij + yij * yij;
        t.a[k] = -xij / l2;
        t.b[k] = 0.75 * xij * yij / l2;
        t.c[k] = (0.25 * xij * xij - 0.5 * yij * yij) / l2;
        t.d[k] = -yij / l2;
        t.e[k] = (0.25 * yij * yij - 0.5 * xij * xij) / l2;
    }
    return t;
}

/// βx = Hx·u and βy = Hy·u (the rotations of the normal) from the six quadratic functions
/// n = (N1 … N6) of the corners and of the midpoints of edges 2–3, 3–1, 1–2 — or from their
/// derivatives, the H being linear in them.
void rotations(const EdgeTerms& t, const double n[6], double hx[9], double hy[9]) {
    const double n4 = n[3], n5 = n[4], n6 = n[5];
    const auto &a = t.a, &b = t.b, &c = t.c, &d = t.d, &e = t.e; // [0] edge 4, [1] 5, [2] 6
    hx[0] = 1.5 * (a[2] * n6 - a[1] * n5);
    hx[1] = b[1] * n5 + b[2] * n6;
    hx[2] = n[0] - c[1] * n5 - c[2] * n6;
    hx[3] = 1.5 * (a[0] * n4 - a[2] * n6);
    hx[4] = b[2] * n6 + b[0] * n4;
    hx[5] = n[1] - c[2] * n6 - c[0] * n4;
    hx[6] = 1.5 * (a[1] * n5 - a[0] * n4);
    hx[7] = b[0] * n4 + b[1] * n5;
    hx[8] = n[2] - c[0] * n4 - c[1] * n5;
    hy[0] = 1.5 * (d[2] * n6 - d[1] * n5);
    hy[1] = -n[0] + e[1] * n5 + e[2] * n6;
    hy[2] = -b[1] * n5 - b[2] * n6;
    hy[3] = 1.5 * (d[0] * n4 - d[2] * n6);
    hy[4] = -n[1] + e[2] * n6 + e[0] * n4;
    hy[5] = -b[2] * n6 - b[0] * n4;
    hy[6] = 1.5 * (d[1] * n5 - d[0] * n4);
    hy[7] = -n[2] + e[0] * n4 + e[1] * n5;
    hy[8] = -b[0] * n4 - b[1] * n5;
}
} // namespace

std::array<double, 81> dkt_stiffness(double x2, double x3, double y3, double rigidity,
                                     double poisson) {
    const double x[3] = {0.0, x2, x3}, y[3] = {0.0, 0.0, y3};
    const EdgeTerms t = edge_terms(x, y);
    const double twice_area = x2 * y3;
    // ∂/∂x = (y31 ∂ξ − y21 ∂η)/2A and ∂/∂y = (−x31 ∂ξ + x21 ∂η)/2A, here y21 = 0.
    const double xi_x = y3 / twice_area, xi_y = -x3 / twice_area, eta_y = x2 / twice_area;
    const double dm[3][3] = {{rigidity, rigidity * poisson, 0.0},
                             {rigidity * poisson, rigidity, 0.0},
                             {0.0, 0.0, 0.5 * rigidity * (1.0 - poisson)}};
    std::array<double, 81> k{};
    // Three interior points of weight A/3: exact for the quadratic integrand.
    static constexpr double gauss[3][2] = {
        {1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}};
    for (const auto& g : gauss) {
        const double xi = g[0], eta = g[1], l = 1.0 - xi - eta;
        // ∂N/∂ξ and ∂N/∂η of N1 = λ(2λ − 1), N2 = ξ(2ξ − 1), N3 = η(2η − 1), N4 = 4ξη,
        // N5 = 4ηλ, N6 = 4ξλ.
        const double n_xi[6] = {1.0 - 4.0 * l, 4.0 * xi - 1.0, 0.0,
                                4.0 * eta,     -4.0 * eta,     4.0 * (l - xi)};
        const double n_eta[6] = {1.0 - 4.0 * l,   0.0,      4.0 * eta - 1.0, 4.0 * xi,
                                 4.0 * (l - eta), -4.0 * xi};
        double hx_xi[9], hy_xi[9], hx_eta[9], hy_eta[9];
        rotations(t, n_xi, hx_xi, hy_xi);
        rotations(t, n_eta, hx_eta, hy_eta);
        double b[3][9]; // curvatures (βx,x, βy,y, βx,y + βy,x) per degree of freedom
        for (int j = 0; j < 9; ++j) {
            b[0][j] = xi_x * hx_xi[j];
            b[1][j] = xi_y * hy_xi[j] + eta_y * hy_eta[j];
            b[2][j] = xi_y * hx_xi[j] + eta_y * hx_eta[j] + xi_x * hy_xi[j];
        }
        const double w = twice_area / 6.0;
        for (int i = 0; i < 9; ++i) {
            double db[3];
            for (int r = 0; r < 3; ++r)
                db[r] = dm[r][0] * b[0][i] + dm[r][1] * b[1][i] + dm[r][2] * b[2][i];
            for (int j = 0; j < 9; ++j)
                k[9 * i + j] += w * (db[0] * b[0][j] + db[1] * b[1][j] + db[2] * b[2][j]);
        }
    }
    return k;
}

} // namespace grainlab::engine
