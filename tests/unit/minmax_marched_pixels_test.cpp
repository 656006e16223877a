// Which pixels a frame leaves to the epipole pass (minmax/marched_pixels.hpp), as their
// rectangle: the cell bounds only skip pixels, so the fast rectangle must be the per-pixel one
// on every query. Random cameras, lights and thresholds, on an image whose sides are not
// multiples of the cell size, cover both answers and the near misses where one pixel inside a
// cell decides.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "minmax/marched_pixels.hpp"

namespace {

using vs::minmax::MarchedPixelQuery;

glm::dvec3 unitVector(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

MarchedPixelQuery randomQuery(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    MarchedPixelQuery q;
    q.width = 61;
    q.height = 47;
    q.forward = unitVector(rng);
    q.up = glm::normalize(glm::cross(glm::cross(q.forward, unitVector(rng)), q.forward));
    q.yfov = 0.5 + 0.9 * u(rng);
    q.zfar = 5.0 + 195.0 * u(rng);
    // The light mostly in or near the view, so that the epipole is often on screen.
    q.l = glm::normalize(q.forward * (u(rng) < 0.5 ? 2.0 : -2.0) * u(rng) + unitVector(rng) * 0.6);
    q.lightDistance = 0.5 + 50.0 * u(rng);
    q.directional = u(rng) < 0.25;
    q.angle = 0.05 * u(rng) * u(rng);
    q.shortRay = (q.directional ? 5.0 : 0.3) * u(rng) * u(rng) * u(rng);
    if (!q.directional && u(rng) < 0.7) {
        q.tailThreshold = 0.3 * u(rng) * u(rng);
        q.sigmaT = 2.0 * u(rng);
    }
    return q;
}

std::string text(const vs::minmax::PixelRect& r) {
    return "[" + std::to_string(r.x0) + ", " + std::to_string(r.x1) + ") x [" +
           std::to_string(r.y0) + ", " + std::to_string(r.y1) + ")";
}

// Expects the cells' rectangle to be the per-pixel one; returns whether any pixel is marched.
bool fastRectIsThePerPixelOne(const MarchedPixelQuery& q, int query) {
    const vs::minmax::PixelRect exact = vs::minmax::marchedPixelBoundsByPixel(q);
    const vs::minmax::PixelRect fast = vs::minmax::marchedPixelBounds(q);
    EXPECT_TRUE(fast == exact) << "query " << query << ": " << text(fast) << " against "
                               << text(exact);
    return !exact.empty();
}

TEST(MinmaxMarchedPixels, TheCellBoundsGiveThePerPixelRectangleOnEveryQuery) {
    std::mt19937 rng(20261220);
    int marched = 0, clear = 0;
    for (int i = 0; i < 3000; ++i) {
        const MarchedPixelQuery q = randomQuery(rng);
        const bool exact = fastRectIsThePerPixelOne(q, i);
        (exact ? marched : clear) += 1;
    }
    // Both answers are common, so neither side is tested by accident.
    EXPECT_GT(marched, 600);
    EXPECT_GT(clear, 600);
}

// The near misses: the epipole inside a cell, between its corners, with a threshold so small
// that only the pixels next to it are marched (or none). A bound that forgot the rays between
// the corners would clear those cells.
TEST(MinmaxMarchedPixels, AnEpipoleBetweenTheCornersOfACellIsFound) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int marched = 0, clear = 0;
    for (int i = 0; i < 2000; ++i) {
        MarchedPixelQuery q;
        q.width = 61;
        q.height = 47;
        q.yfov = 0.8;
        q.zfar = 100.0;
        q.lightDistance = 10.0;
        // The light straight ahead, a few pixels off the axis (a pixel is ~0.017 rad).
        const glm::dvec3 right = glm::cross(q.forward, q.up);
        q.l = glm::normalize(q.forward + 0.15 * u(rng) * right + 0.15 * u(rng) * q.up);
        q.angle = 0.004 + 0.006 * (u(rng) + 1.0);
        const bool exact = fastRectIsThePerPixelOne(q, i);
        (exact ? marched : clear) += 1;
    }
    EXPECT_GT(marched, 200);
    EXPECT_GT(clear, 200);
}

}  // namespace
