#include "scenes.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "textures.hpp"

namespace vs::scenegen {
namespace {

using glm::dvec3;

constexpr int kColumnSides = 16;
constexpr int kTrunkSides = 12;

/// Deterministic generator (splitmix64): the std distributions are not specified
/// bit-exactly, and the scenes must come out the same on every standard library.
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    double uniform(double lo, double hi) {
        state_ += 0x9e3779b97f4a7c15ULL;
        uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
    }

private:
    uint64_t state_;
};

/// Square ground quad of the given half size around the origin, facing +Y.
void addGround(MeshBuilder& mesh, double halfSize) {
    const double s = 2.0 * halfSize;
    mesh.addQuad({-halfSize, 0.0, halfSize}, {s, 0.0, 0.0}, {0.0, 0.0, -s});
}

SurfaceDesc surface(const char* name, glm::dvec3 colour) {
    SurfaceDesc s;
    s.name = name;
    s.baseColor = glm::dvec4(colour, 1.0);
    return s;
}

}  // namespace

SceneDesc makeColonnade() {
    SceneDesc scene;
    scene.fileName = "colonnade.gltf";

    // Nine columns on plinths in an arcade wall; the spot light stands high behind it. The
    // wall above the columns reaches past the top of the spot cone, so the only light on the
    // camera's side comes between the columns: the beams stand out against dark fog instead
    // of drowning in light that spilled over the top.
    SurfaceDesc floor = surface("floor", {0.55, 0.52, 0.48});
    addGround(floor.mesh, 14.0);
    SurfaceDesc stone = surface("columns", {0.75, 0.72, 0.66});
    constexpr int kColumns = 9;
    constexpr double kSpacing = 1.5;
    for (int i = 0; i < kColumns; ++i) {
        const double x = (i - (kColumns - 1) / 2.0) * kSpacing;
        stone.mesh.addBox({x - 0.4, 0.0, -0.4}, {x + 0.4, 0.3, 0.4});     // plinth
        stone.mesh.addCylinder({x, 0.3, 0.0}, 0.28, 3.45, kColumnSides);  // shaft
        stone.mesh.addBox({x - 0.4, 3.75, -0.4}, {x + 0.4, 4.0, 0.4});    // capital
    }
    SurfaceDesc wall = surface("wall", {0.62, 0.58, 0.52});
    wall.mesh.addBox({-6.6, 4.0, -0.45}, {6.6, 8.0, 0.45});  // lintel and the wall above
    scene.surfaces.push_back(std::move(floor));
    scene.surfaces.push_back(std::move(stone));
    scene.surfaces.push_back(std::move(wall));

    scene.camera.eye = {-1.5, 1.7, 9.5};
    scene.camera.target = {0.3, 1.9, 0.0};
    scene.camera.yfov = 0.8;
    scene.camera.znear = 0.1;
    // Nothing is lit behind the light (it points forwards): a near far plane only shortens
    // the ray-march steps.
    scene.camera.zfar = 25.0;

    scene.light.kind = LightKind::Spot;
    scene.light.position = {1.0, 11.0, -7.0};
    scene.light.target = {0.0, 1.0, 1.5};
    scene.light.color = {1.0, 0.9, 0.75};
    scene.light.intensity = 5000.0;
    scene.light.innerConeAngle = 0.3;
    scene.light.outerConeAngle = 0.42;

    scene.medium = MediumDesc{{0.04, 0.04, 0.04}, {0.01, 0.01, 0.01}, 0.3};
    return scene;
}

SceneDesc makeWindowRoom() {
    SceneDesc scene;
    scene.fileName = "window_room.gltf";
    // 16 x 16 tiles in a 128 x 128 texture (power-of-two sizes keep the validator quiet); the
    // 6 x 8 m floor uses 12 x 16 of them: 0.5 m tiles.
    scene.textures.push_back(makeFloorTiles(16, 16, 8));

    // A closed 6 x 3 x 8 m room of 0.2 m thick walls (solid boxes, so the shadow map is
    // closed whichever faces the renderer culls); the only opening is the window in the
    // -Z wall, filled with a grate.
    constexpr double kW = 3.0, kH = 3.0, kD = 4.0, kT = 0.2;
    constexpr double kWinX = 0.9, kWinY0 = 1.0, kWinY1 = 2.4;
    SurfaceDesc floor = surface("floor", {1.0, 1.0, 1.0});
    floor.baseColorTexture = 0;
    // The floor's top face is a quad of its own, textured, just above the slab.
    floor.mesh.addQuad({-kW, 0.0, kD}, {2 * kW, 0.0, 0.0}, {0.0, 0.0, -2 * kD}, {0.75, 1.0});
    SurfaceDesc walls = surface("walls", {0.7, 0.68, 0.62});
    // Walls reach 0.1 m into the floor and ceiling slabs: overlapping solids leave no slit
    // for light to leak through.
    constexpr double kLo = -0.1, kHi = kH + 0.1;
    walls.mesh.addBox({-kW - kT, -kT, -kD - kT}, {kW + kT, -0.001, kD + kT});  // floor slab
    walls.mesh.addBox({-kW - kT, kH, -kD - kT}, {kW + kT, kH + kT, kD + kT});  // ceiling
    walls.mesh.addBox({-kW - kT, kLo, -kD - kT}, {-kW, kHi, kD + kT});         // left
    walls.mesh.addBox({kW, kLo, -kD - kT}, {kW + kT, kHi, kD + kT});           // right
    walls.mesh.addBox({-kW, kLo, kD}, {kW, kHi, kD + kT});                     // back
    // Window wall around the opening.
    walls.mesh.addBox({-kW, kLo, -kD - kT}, {-kWinX, kHi, -kD});
    walls.mesh.addBox({kWinX, kLo, -kD - kT}, {kW, kHi, -kD});
    walls.mesh.addBox({-kWinX, kLo, -kD - kT}, {kWinX, kWinY0, -kD});
    walls.mesh.addBox({-kWinX, kWinY1, -kD - kT}, {kWinX, kHi, -kD});
    SurfaceDesc iron = surface("grate", {0.08, 0.08, 0.08});
    constexpr int kBarsX = 8, kBarsY = 3;
    constexpr double kBar = 0.02;  // half thickness
    for (int i = 1; i <= kBarsX; ++i) {
        const double x = -kWinX + 2 * kWinX * i / (kBarsX + 1);
        iron.mesh.addBox({x - kBar, kWinY0, -kD - 0.14}, {x + kBar, kWinY1, -kD - 0.06});
    }
    for (int j = 1; j <= kBarsY; ++j) {
        const double y = kWinY0 + (kWinY1 - kWinY0) * j / (kBarsY + 1);
        iron.mesh.addBox({-kWinX, y - kBar, -kD - 0.14}, {kWinX, y + kBar, -kD - 0.06});
    }
    SurfaceDesc wood = surface("crate", {0.45, 0.3, 0.18});
    wood.mesh.addBox({0.6, 0.0, -1.2}, {1.4, 0.8, -0.4});
    scene.surfaces.push_back(std::move(floor));
    scene.surfaces.push_back(std::move(walls));
    scene.surfaces.push_back(std::move(iron));
    scene.surfaces.push_back(std::move(wood));

    scene.camera.eye = {-1.2, 1.5, 3.3};
    scene.camera.target = {0.0, 1.7, -4.0};
    scene.camera.yfov = 0.9;
    scene.camera.znear = 0.05;
    scene.camera.zfar = 25.0;

    scene.light.kind = LightKind::Point;
    scene.light.position = {0.6, 3.2, -8.0};
    scene.light.color = {1.0, 0.95, 0.85};
    scene.light.intensity = 600.0;

    scene.medium = MediumDesc{{0.05, 0.05, 0.05}, {0.01, 0.01, 0.01}, 0.0};
    return scene;
}

SceneDesc makeProjector() {
    SceneDesc scene;
    scene.fileName = "projector.gltf";
    scene.textures.push_back(makeRoseWindow(64));

    // A tilted projector throws a stained-glass rose window onto the floor; a column, a
    // floating slab and a low block stand in the beam.
    SurfaceDesc floor = surface("floor", {0.6, 0.6, 0.6});
    addGround(floor.mesh, 8.0);
    SurfaceDesc props = surface("props", {0.7, 0.7, 0.72});
    props.mesh.addCylinder({0.3, 0.0, 0.6}, 0.3, 2.2, kColumnSides);
    // The slab hangs across the beam, square to it, and cuts a dark tunnel into the light.
    const dvec3 lightPos{-3.0, 6.0, -2.0}, lightTarget{0.5, 0.0, 0.5};
    const dvec3 axis = glm::normalize(lightTarget - lightPos);
    const dvec3 side = glm::normalize(glm::cross(axis, dvec3(0.0, 1.0, 0.0)));
    props.mesh.addOrientedBox(lightPos + 3.2 * axis, side, glm::cross(axis, side), axis,
                              {0.55, 0.35, 0.05});
    props.mesh.addBox({-0.2, 0.0, -1.6}, {0.6, 0.5, -1.0});
    scene.surfaces.push_back(std::move(floor));
    scene.surfaces.push_back(std::move(props));

    scene.camera.eye = {-5.5, 2.6, 7.5};
    scene.camera.target = {-0.4, 2.7, -0.5};
    scene.camera.yfov = 0.8;
    scene.camera.znear = 0.1;
    scene.camera.zfar = 25.0;

    scene.light.kind = LightKind::Spot;
    scene.light.position = lightPos;
    scene.light.target = lightTarget;
    scene.light.up = {0.0, 0.0, -1.0};
    scene.light.color = {1.0, 1.0, 1.0};
    scene.light.intensity = 3000.0;
    scene.light.innerConeAngle = 0.44;
    scene.light.outerConeAngle = 0.5;
    scene.light.texture = 0;

    scene.medium = MediumDesc{{0.05, 0.05, 0.05}, {0.01, 0.01, 0.01}, 0.5};
    return scene;
}

SceneDesc makeCanopy() {
    SceneDesc scene;
    scene.fileName = "canopy.gltf";

    // Four trunks under a roof of overlapping foliage clumps (flat irregular 10-gons) with
    // holes: sunlight comes down through the holes as separate slanted shafts. Loose leaves
    // would need thousands of quads for the same cover, and a sparse canopy lights the fog
    // everywhere and shows no shafts at all.
    SurfaceDesc ground = surface("ground", {0.35, 0.42, 0.25});
    ground.mesh.addQuad({-20.0, 0.0, 10.0}, {40.0, 0.0, 0.0}, {0.0, 0.0, -42.0});
    SurfaceDesc bark = surface("trunks", {0.3, 0.22, 0.15});
    SurfaceDesc foliage = surface("foliage", {0.22, 0.4, 0.13});
    const dvec3 trunks[] = {
        {-3.0, 0.0, -1.0}, {2.4, 0.0, -2.6}, {-0.8, 0.0, -5.6}, {3.4, 0.0, -8.0}};
    for (const dvec3& t : trunks) {
        bark.mesh.addCylinder(t, 0.2, 4.2, kTrunkSides);
    }
    Random rng(20110219);  // any fixed seed; this one is the paper's conference date
    // Clumps on a jittered 1.9 m grid; radii of 1.1-1.5 m close most of the grid, leave small
    // gaps at random, and the missing clumps make the big holes.
    constexpr double kCell = 1.9;
    constexpr int kCols = 11, kRows = 10;
    constexpr int kHoles[][2] = {{4, 6}, {6, 5}, {3, 4}, {5, 3}, {7, 7}, {4, 1},
                                 {7, 2}, {2, 7}, {6, 8}, {8, 4}, {5, 0}};
    for (int row = 0; row < kRows; ++row) {
        for (int col = 0; col < kCols; ++col) {
            const dvec3 base{-10.45 + kCell * (col + 0.5) + rng.uniform(-0.3, 0.3),
                             rng.uniform(3.8, 4.3),
                             5.7 - kCell * (row + 0.5) + rng.uniform(-0.3, 0.3)};
            const double radius = rng.uniform(1.1, 1.5);
            const double thickness = rng.uniform(0.3, 0.55);
            std::vector<double> radii(10);
            for (double& r : radii) {
                r = radius * rng.uniform(0.8, 1.15);
            }
            bool hole = false;
            for (const auto& h : kHoles) {
                hole = hole || (h[0] == col && h[1] == row);
            }
            if (!hole) {
                foliage.mesh.addPrism(base, radii, thickness);
            }
        }
    }
    // Beyond the clumps the roof closes as flat slabs. Without them the camera would see,
    // under the edge of the canopy, fog lit by the open sun that outshines every shaft.
    // They reach past the ground on the sun's side (-X) so that no sunlit ground shows.
    foliage.mesh.addBox({-28.0, 4.3, -33.0}, {20.0, 4.6, -13.0});
    foliage.mesh.addBox({-28.0, 4.3, 5.5}, {20.0, 4.6, 10.0});
    foliage.mesh.addBox({-28.0, 4.3, -13.0}, {-10.2, 4.6, 5.5});
    foliage.mesh.addBox({10.2, 4.3, -13.0}, {20.0, 4.6, 5.5});
    scene.surfaces.push_back(std::move(ground));
    scene.surfaces.push_back(std::move(bark));
    scene.surfaces.push_back(std::move(foliage));

    // zfar ends every camera ray under the roof: none reaches the open sunlit fog.
    scene.camera.eye = {0.5, 1.7, 4.5};
    scene.camera.target = {-0.5, 2.1, -3.0};
    scene.camera.yfov = 0.8;
    scene.camera.znear = 0.1;
    scene.camera.zfar = 30.0;

    // The sun travels almost parallel to the image plane: its epipole is far off screen.
    scene.light.kind = LightKind::Directional;
    scene.light.position = {-5.0, 10.0, 0.0};
    scene.light.target = scene.light.position + dvec3(0.5, -0.85, 0.08);
    scene.light.color = {1.0, 0.95, 0.85};
    scene.light.intensity = 8.0;

    // Slightly blue fog (more scattering at short wavelengths): per-channel sigma_t.
    scene.medium = MediumDesc{{0.04, 0.05, 0.065}, {0.01, 0.01, 0.01}, 0.2};
    return scene;
}

SceneDesc makeUnshadowed() {
    SceneDesc scene;
    scene.fileName = "unshadowed.gltf";
    // No geometry at all: every camera ray is lit over its whole length up to zfar, so the
    // thin-medium closed form of algorithm.md section 3 holds at every pixel.
    scene.camera.eye = {0.0, 1.5, 0.0};
    scene.camera.target = {0.0, 1.5, -1.0};
    scene.camera.yfov = 0.8;
    scene.camera.znear = 0.1;
    scene.camera.zfar = 40.0;

    scene.light.kind = LightKind::Point;
    scene.light.position = {1.2, 2.3, -6.0};
    scene.light.color = {1.0, 1.0, 1.0};
    scene.light.intensity = 3000.0;

    scene.medium = MediumDesc{{0.001, 0.001, 0.001}, {0.0, 0.0, 0.0}, 0.0};
    return scene;
}

std::vector<SceneDesc> makeAllScenes() {
    std::vector<SceneDesc> scenes;
    scenes.push_back(makeColonnade());
    scenes.push_back(makeWindowRoom());
    scenes.push_back(makeProjector());
    scenes.push_back(makeCanopy());
    scenes.push_back(makeUnshadowed());
    return scenes;
}

}  // namespace vs::scenegen
