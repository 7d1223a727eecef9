#pragma once

#include "dem/walls/mesh_candidates.h"
#include "dem/walls/mesh_motion.h"
#include "dem/walls/plane_wall.h"
#include "dem/walls/triangle_mesh.h"

#include <memory>
#include <vector>

namespace beltsim::dem {

// All walls of a scene under one numbering: wall ids count planes and meshes in the order added.
class WallSet
{
public:
  int add_plane(const PlaneWall& w);
  int add_mesh(TriangleMesh mesh);

  int size() const { return static_cast<int>(entries_.size()); }
  bool is_mesh(int wall) const { return entries_.at(wall).mesh; }
  PlaneWall& plane(int wall) { return planes_.at(index_of(wall, false)); }
  const PlaneWall& plane(int wall) const { return planes_.at(index_of(wall, false)); }
  TriangleMesh& mesh(int wall) { return meshes_.at(index_of(wall, true)); }
  const TriangleMesh& mesh(int wall) const { return meshes_.at(index_of(wall, true)); }
  int material(int wall) const;

  const std::vector<PlaneWall>& planes() const { return planes_; }
  const std::vector<int>& plane_ids() const { return plane_ids_; }
  std::vector<TriangleMesh>& meshes() { return meshes_; }
  const std::vector<TriangleMesh>& meshes() const { return meshes_; }
  const std::vector<int>& mesh_ids() const { return mesh_ids_; }
  const MeshCandidates& candidates(std::size_t mesh_index) const { return candidates_[mesh_index]; }

  // The motion of mesh wall `wall` from now on (null: it stays where it is).
  void set_motion(int wall, std::unique_ptr<MeshMotion> motion);
  MeshMotion* motion(int wall) { return motions_.at(index_of(wall, true)).get(); }
  // Places every moving mesh at time level t; `last_contacts` are the step before's.
  void place_meshes(double t, double dt, const WallContactList& last_contacts);
  // Largest mesh vertex displacement since the last rebuild_candidates().
  double max_displacement() const;
  // Rebuilds the mesh candidates and the near particles for the current particle positions.
  void rebuild_candidates(const ParticleStore& p, const LinkedCells& cells, double skin);
  // False once a wall was added after the last rebuild_candidates().
  bool candidates_current() const { return candidates_current_; }
  // The owned particles, in index order, within their radius plus the skin of some wall at the
  // last rebuild: until the next one only they can touch a wall, and in a bulk they are few.
  const std::vector<std::size_t>& near_particles() const { return near_; }

private:
  struct Entry
  {
    bool mesh;
    std::size_t index;
  };
  std::size_t index_of(int wall, bool mesh) const;

  std::vector<Entry> entries_;
  std::vector<PlaneWall> planes_;
  std::vector<int> plane_ids_;
  std::vector<TriangleMesh> meshes_;
  std::vector<int> mesh_ids_;
  std::vector<std::unique_ptr<MeshMotion>> motions_; // by mesh index
  std::vector<MeshCandidates> candidates_;
  std::vector<std::size_t> near_;
  bool candidates_current_ = false;
};

} // namespace beltsim::dem
