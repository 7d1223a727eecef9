#include "dem/walls/wall_set.h"

#include <algorithm>
#include <stdexcept>

namespace beltsim::dem {

int WallSet::add_plane(const PlaneWall& w)
{
  PlaneWall p = w;
  p.normal.normalize();
  planes_.push_back(p);
  plane_ids_.push_back(size());
  entries_.push_back({false, planes_.size() - 1});
  candidates_current_ = false;
  return size() - 1;
}

int WallSet::add_mesh(TriangleMesh mesh)
{
  meshes_.push_back(std::move(mesh));
  mesh_ids_.push_back(size());
  motions_.emplace_back();
  candidates_.emplace_back();
  entries_.push_back({true, meshes_.size() - 1});
  candidates_current_ = false;
  return size() - 1;
}

std::size_t WallSet::index_of(int wall, bool mesh) const
{
  const Entry& e = entries_.at(wall);
  if (e.mesh != mesh)
    throw std::invalid_argument(mesh ? "wall is not a mesh" : "wall is not a plane");
  return e.index;
}

int WallSet::material(int wall) const
{
  return is_mesh(wall) ? mesh(wall).material() : plane(wall).material;
}

void WallSet::set_motion(int wall, std::unique_ptr<MeshMotion> motion)
{
  motions_.at(index_of(wall, true)) = std::move(motion);
}

void WallSet::place_meshes(double t, double dt, const WallContactList& last_contacts)
{
  for (std::size_t m = 0; m < meshes_.size(); ++m)
    if (motions_[m])
      motions_[m]->place({t, dt, mesh_ids_[m], last_contacts}, meshes_[m]);
}

double WallSet::max_displacement() const
{
  double d = 0.0;
  for (const auto& m : meshes_)
    d = std::max(d, m.max_displacement());
  return d;
}

void WallSet::rebuild_candidates(const ParticleStore& p, const LinkedCells& cells, double skin)
{
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    candidates_[m].build(meshes_[m], p, cells, skin);
    meshes_[m].mark_positions();
  }
  near_.clear();
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const double reach = p.radius[i] + skin;
    const bool near = std::any_of(planes_.begin(), planes_.end(),
                                  [&](const PlaneWall& w) { return w.distance(p.x[i]) < reach; }) ||
                      std::any_of(candidates_.begin(), candidates_.end(),
                                  [&](const MeshCandidates& c) { return c.row_size(i) > 0; });
    if (near)
      near_.push_back(i);
  }
  candidates_current_ = true;
}

} // namespace beltsim::dem
