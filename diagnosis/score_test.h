#pragma once
// Step 5 of the diagnosis: the Lagrange-multiplier (score) test of a candidate's signature
// against the residual, after projecting out the directions of parameters that are already
// fitted.  With whitened residual r, whitened nuisance Jacobian X and candidate signature z,
//   M = I - X (X'X)^-1 X',  LM = (z' M r)^2 / (z' M z)
// (one parameter per candidate), chi^2_1 under the null.  LM is the chi^2 the candidate's
// Gauss-Newton step u = z'Mr / z'Mz would remove.

#include <Eigen/Dense>
#include <vector>

namespace beltsim::diagnosis {

// Cells that share one error of variance `variance`, entering cell k with weight loading[k]
// (all ones if empty): a packing offsets each pad's phase bins alike (loading one, variance in
// Pa^2) and scales its swing (loading the cycle shape about its mean [Pa], variance relative).
struct SharedError
{
  std::vector<std::size_t> cells;
  double variance = 0.0;
  std::vector<double> loading; // per entry of `cells`; empty: 1
};

class ProjectedFrame
{
public:
  // `sigma`: each cell's own standard deviation; `shared`: errors common to groups of cells
  // (groups may overlap); `nuisance`: one column per fitted parameter, in the cells' units per
  // unit of the parameter (may have no columns).
  ProjectedFrame(std::vector<double> sigma, std::vector<SharedError> shared,
                 const Eigen::MatrixXd& nuisance);

  // W cells with W'W the inverse of the covariance D + sum_g v_g a_g a_g', D = diag(sigma^2).
  // One shared error after the other, by Sherman-Morrison: W = B_n ... B_1 D^-1/2 with
  // B_g = I - c_g u_g u_g', u_g the unit vector along b_g = B_(g-1) ... B_1 D^-1/2 a_g and
  // c_g = 1 - 1 / sqrt(1 + v_g |b_g|^2): each B_g whitens its error in what the ones before
  // left, and B_g b_g = b_g / sqrt(1 + v_g |b_g|^2).
  Eigen::VectorXd whiten(const std::vector<double>& cells) const;
  // W' v: what a whitened direction v weighs each cell with, v'W d = (W'v)'d.
  Eigen::VectorXd weights(const Eigen::VectorXd& v) const;
  Eigen::VectorXd project(const Eigen::VectorXd& w) const; // M w
  // Whitened and projected.
  Eigen::VectorXd reduce(const std::vector<double>& cells) const { return project(whiten(cells)); }
  std::size_t degrees_of_freedom() const { return sigma_.size() - q_.cols(); }

private:
  struct Reflector // one B_g = I - c u u'
  {
    Eigen::VectorXd u;
    double c = 0.0;
  };
  Eigen::VectorXd shared_part(Eigen::VectorXd w) const;            // B_n ... B_1 w
  Eigen::VectorXd shared_part_transposed(Eigen::VectorXd w) const; // B_1 ... B_n w

  std::vector<double> sigma_;
  std::vector<Reflector> reflectors_;
  Eigen::MatrixXd q_; // orthonormal basis of the whitened nuisance columns
};

struct Score
{
  double lm = 0.0;          // (z'Mr)^2 / z'Mz
  double information = 0.0; // z'Mz: 1 / variance of the step
  double step = 0.0;        // Gauss-Newton step z'Mr / z'Mz, in the signature's parameter
};

// Both vectors whitened and projected (ProjectedFrame::reduce).
Score score_test(const Eigen::VectorXd& residual, const Eigen::VectorXd& signature);

// Cosine of two projected signatures: above 0.9 the data cannot tell them apart.
double signature_cosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

} // namespace beltsim::diagnosis
