// Triangles of one OBJ polygon face. OBJ faces may have any number of corners and real
// files hold concave ones (an L-shaped floor, a letter); a fan from the first corner,
// tinyobjloader's own triangulation, covers area outside a concave polygon. So every
// face of four or more corners is ear clipped in its own plane: projected onto the plane
// perpendicular to its Newell normal, an ear (a convex corner whose triangle holds no
// other corner) is cut off until a triangle remains. That gives n - 2 triangles inside
// any simple polygon, convex or not, in the face's winding.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace vkphong::import {

// Newell's normal of a polygon: its direction is the normal of the polygon's best-fit
// plane, on the side from which the corners run counter-clockwise, and its length twice
// the polygon's area (so zero for a polygon without area). Exact for planar polygons,
// robust for nearly planar ones.
glm::dvec3 newellNormal(std::span<const glm::dvec3> corners);

// Corner indices into the polygon, three a triangle.
using CornerTriangle = std::array<std::uint32_t, 3>;

// Reuses its buffers, so triangulating millions of faces allocates rarely.
class EarClipper {
public:
    // The polygon's n - 2 triangles, counter-clockwise about `normal` (the polygon's
    // Newell normal, not zero) as the polygon is. A polygon that is not simple (its edges
    // cross) has no ear at some step: the most convex corner is cut then and at every
    // later step (no more ear tests), so there are still n - 2 triangles covering it as
    // well as its winding allows.
    const std::vector<CornerTriangle>& triangulate(std::span<const glm::dvec3> corners, const glm::dvec3& normal);

private:
    bool isEar(std::size_t at) const;
    double turn(std::size_t at) const;  // > 0: the corner is convex
    void clip(std::size_t at);

    std::vector<glm::dvec2> points_;   // the corners in the polygon's plane
    std::vector<std::uint32_t> left_;  // corners not yet cut off, in polygon order
    std::vector<CornerTriangle> triangles_;
};

}  // namespace vkphong::import
