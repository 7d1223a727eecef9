#pragma once

#include "dem/walls/triangle_mesh.h"

#include <cstddef>

namespace beltsim::dem {

struct MeshContact
{
  int triangle;
  Vec3 point;  // closest point on the mesh
  Vec3 bary;   // its barycentric weights in `triangle`
  Vec3 normal; // unit, from the point towards the sphere centre
  double overlap;
};

// Contacts of a sphere (centre c, radius r) with the candidate triangles of a mesh.  Each
// touched surface feature yields one contact, so a sphere resting on several coplanar triangles
// feels one force:
//  - a face contact always counts;
//  - an edge contact counts only if the centre lies outside the face region of the neighbouring
//    triangle too (so it is a true convex-edge contact), and only from the lower-numbered of the
//    two triangles;
//  - a vertex contact counts only if the centre lies in the vertex's own Voronoi cone, i.e.
//    (c - v).(w - v) <= 0 for every neighbour w, and only from the vertex's owner triangle;
//  - contacts whose points coincide (a centre exactly above a shared edge) are merged.
// Returns the number written to out (at most max_out).
int find_mesh_contacts(const TriangleMesh& mesh, const int* candidates, std::size_t n_candidates,
                       const Vec3& c, double r, MeshContact* out, int max_out);

} // namespace beltsim::dem
