#include "solvers/optimize/simplicial_ldlt.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace fa {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// A symmetric positive definite matrix stored as its upper triangle: a grid's 5-point coupling
// plus `extra` random far couplings (as the scaffold adds), random values, dominant diagonal.
// `isolated` unknowns couple with nothing but themselves.
SparseMatrix random_upper(int side, int extra, std::uint32_t seed, int isolated = 0) {
  const int n = side * side + isolated;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> node(0, side * side - 1);
  std::vector<Eigen::Triplet<double>> entries;
  auto couple = [&](int a, int b) {
    if (a == b) return;
    entries.emplace_back(std::min(a, b), std::max(a, b), value(random));
  };
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      if (x + 1 < side) couple(y * side + x, y * side + x + 1);
      if (y + 1 < side) couple(y * side + x, (y + 1) * side + x);
    }
  for (int k = 0; k < extra; ++k) couple(node(random), node(random));
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, 12.0 + value(random));
  SparseMatrix upper(n, n);
  upper.setFromTriplets(entries.begin(), entries.end(), [](double a, double) { return a; });
  upper.makeCompressed();
  return upper;
}

void randomize_values(SparseMatrix& upper, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int c = 0; c < upper.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(upper, c); it; ++it) it.valueRef() = (it.row() == c ? 12.0 : 0.0) + value(random);
}

Eigen::VectorXd rhs(int n) {
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(0.7 * i) + 0.1 * i;
  return b;
}

// Bit for bit: the ordering, the factor's diagonal and the solution of Eigen's own LDLᵀ.
void expect_same_as_eigen(const SimplicialLdlt& ours, const SparseMatrix& upper) {
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper> eigen;
  eigen.analyzePattern(upper);
  eigen.factorize(upper);
  ASSERT_EQ(eigen.info(), Eigen::Success);
  ASSERT_EQ(ours.info(), Eigen::Success);
  EXPECT_TRUE(ours.permutationP().indices() == eigen.permutationP().indices());
  EXPECT_TRUE(ours.vectorD() == eigen.vectorD());
  const Eigen::VectorXd b = rhs(static_cast<int>(upper.rows()));
  const Eigen::VectorXd x = ours.solve(b), y = eigen.solve(b);
  EXPECT_TRUE(x == y) << (x - y).norm();
  EXPECT_LT((upper.selfadjointView<Eigen::Upper>() * x - b).norm(), 1e-10 * b.norm());
}

TEST(SimplicialLdlt, FactorsEveryNewValueAsEigensLdltDoesBitForBit) {
  SparseMatrix upper = random_upper(30, 200, 1);
  SimplicialLdlt ldlt;
  ldlt.analyze(upper);
  for (std::uint32_t round = 0; round < 4; ++round) {
    if (round > 0) randomize_values(upper, round);
    ldlt.factorize(upper);
    expect_same_as_eigen(ldlt, upper);
  }
}

TEST(SimplicialLdlt, ANewPatternIsOrderedAndFactoredAsEigensIs) {
  SimplicialLdlt ldlt;
  for (std::uint32_t seed = 0; seed < 5; ++seed) {
    // Patterns that grow (more far couplings) and change size, with isolated unknowns.
    const SparseMatrix upper = random_upper(12 + 4 * static_cast<int>(seed), 20 * static_cast<int>(seed), seed,
                                            static_cast<int>(seed % 2));
    ldlt.analyze(upper);
    ldlt.factorize(upper);
    expect_same_as_eigen(ldlt, upper);
  }
}

TEST(SimplicialLdlt, AnIndefiniteMatrixIsReported) {
  SparseMatrix upper = random_upper(6, 0, 3);
  SimplicialLdlt ldlt;
  ldlt.analyze(upper);
  upper.coeffRef(5, 5) = 0.0;  // a zero pivot: D would hold a zero
  for (int c = 0; c < upper.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(upper, c); it; ++it)
      if (it.row() == 5 || c == 5) it.valueRef() = 0.0;
  ldlt.factorize(upper);
  EXPECT_EQ(ldlt.info(), Eigen::NumericalIssue);
}

}  // namespace
}  // namespace fa
