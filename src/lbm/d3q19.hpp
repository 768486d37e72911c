#pragma once
// D3Q19 velocity set, ordering A of docs/reference/literature.md: opposite directions are
// adjacent pairs (1,2), (3,4), ... so opp(q) = q + 1 for odd q, q - 1 for even q > 0.
namespace qs::lbm::d3q19 {

inline constexpr int Q = 19;
inline constexpr int c[Q][3] = {{0, 0, 0},  {1, 0, 0},   {-1, 0, 0}, {0, 1, 0},  {0, -1, 0},
                                {0, 0, 1},  {0, 0, -1},  {1, 1, 0},  {-1, -1, 0}, {1, 0, 1},
                                {-1, 0, -1}, {0, 1, 1},  {0, -1, -1}, {1, -1, 0}, {-1, 1, 0},
                                {1, 0, -1}, {-1, 0, 1},  {0, 1, -1}, {0, -1, 1}};
inline constexpr double w[Q] = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
inline constexpr int opp[Q] = {0, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13, 16, 15, 18, 17};
inline constexpr double cs2 = 1.0 / 3.0;

}  // namespace qs::lbm::d3q19
