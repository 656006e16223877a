#include "house.hpp"

#include <cmath>
#include <cstdint>
#include <string>

namespace vs::scenegen {
namespace {

using glm::dvec3;

// The plan: a grid of kRoomsX x kRoomsZ rooms, each kRoom metres square, kHeight high, under
// a gable roof whose ridge runs along x.
constexpr int kRoomsX = 4;
constexpr int kRoomsZ = 3;
constexpr double kRoom = 4.0;
constexpr double kHeight = 3.0;
constexpr double kWall = 0.2;
constexpr double kHalfX = kRoomsX * kRoom / 2.0;
constexpr double kHalfZ = kRoomsZ * kRoom / 2.0;
constexpr double kRidge = 5.6;     // height of the ridge
constexpr double kOverhang = 0.5;  // of the roof past the walls
constexpr int kLegSides = 10;

/// The house's materials, each a surface that later nodes share (SurfaceDesc::sharedMaterial).
enum Material : uint32_t {
    Ground,
    Floor,
    ExteriorWall,
    InteriorWall,
    WindowFrame,
    Door,
    RoofTile,
    Rafter,
    Chimney,
    TableWood,
    ChairFabric,
    BedFrame,
    Linen,
    ShelfWood,
    BookRed,
    BookBlue,
    BookGreen,
    LampMetal,
    LampShade,
    Rug,
    FencePost,
    kMaterialCount
};

struct MaterialColour {
    const char* name;
    dvec3 colour;
};

constexpr MaterialColour kMaterials[kMaterialCount] = {
    {"ground", {0.42, 0.45, 0.36}},        {"floor", {0.55, 0.42, 0.30}},
    {"exterior wall", {0.80, 0.76, 0.68}}, {"interior wall", {0.86, 0.84, 0.80}},
    {"window frame", {0.92, 0.92, 0.90}},  {"door", {0.45, 0.30, 0.20}},
    {"roof tile", {0.55, 0.25, 0.18}},     {"rafter", {0.40, 0.30, 0.22}},
    {"chimney", {0.50, 0.32, 0.28}},       {"table wood", {0.60, 0.45, 0.30}},
    {"chair fabric", {0.35, 0.42, 0.55}},  {"bed frame", {0.50, 0.38, 0.28}},
    {"linen", {0.90, 0.88, 0.84}},         {"shelf wood", {0.58, 0.48, 0.36}},
    {"book red", {0.62, 0.18, 0.15}},      {"book blue", {0.18, 0.28, 0.58}},
    {"book green", {0.20, 0.45, 0.25}},    {"lamp metal", {0.70, 0.70, 0.72}},
    {"lamp shade", {0.95, 0.90, 0.75}},    {"rug", {0.60, 0.25, 0.30}},
    {"fence post", {0.48, 0.40, 0.32}},
};

class HouseBuilder {
public:
    explicit HouseBuilder(SceneDesc& scene) : scene_(scene) {
        // One material-owning surface per material, first: each holds a first piece of its
        // kind, so that it is never empty.
        for (uint32_t m = 0; m < kMaterialCount; ++m) {
            SurfaceDesc s;
            s.name = kMaterials[m].name;
            s.baseColor = glm::dvec4(kMaterials[m].colour, 1.0);
            scene_.surfaces.push_back(std::move(s));
        }
    }

    /// A new node of material `m`; the first node of each material is its owner.
    MeshBuilder& node(Material m, const std::string& name) {
        if (!used_[m]) {
            used_[m] = true;
            scene_.surfaces[m].name = name;
            return scene_.surfaces[m].mesh;
        }
        SurfaceDesc s;
        s.name = name;
        s.sharedMaterial = m;
        scene_.surfaces.push_back(std::move(s));
        return scene_.surfaces.back().mesh;
    }

private:
    SceneDesc& scene_;
    bool used_[kMaterialCount] = {};
};

/// A wall along x (alongX) or z from `a` to `b` on the floor (a < b on that axis), with an
/// opening from `openLo` to `openHi` along it, between heights `sill` and `top` (sill 0: a
/// door). `thickness` is across the wall.
void addWall(MeshBuilder& mesh, bool alongX, double across, double a, double b, double openLo,
             double openHi, double sill, double top) {
    auto box = [&](double lo, double hi, double y0, double y1) {
        if (alongX) {
            mesh.addBox({lo, y0, across - kWall / 2}, {hi, y1, across + kWall / 2});
        } else {
            mesh.addBox({across - kWall / 2, y0, lo}, {across + kWall / 2, y1, hi});
        }
    };
    box(a, openLo, 0.0, kHeight);
    box(openHi, b, 0.0, kHeight);
    if (sill > 0.0) {
        box(openLo, openHi, 0.0, sill);
    }
    box(openLo, openHi, top, kHeight);
}

/// A window's frame and cross mullions in the opening [lo, hi] x [sill, top].
void addWindow(MeshBuilder& mesh, bool alongX, double across, double lo, double hi, double sill,
               double top) {
    constexpr double kBar = 0.06;
    auto box = [&](double u0, double u1, double y0, double y1) {
        if (alongX) {
            mesh.addBox({u0, y0, across - 0.04}, {u1, y1, across + 0.04});
        } else {
            mesh.addBox({across - 0.04, y0, u0}, {across + 0.04, y1, u1});
        }
    };
    const double mid = 0.5 * (lo + hi);
    const double midY = 0.5 * (sill + top);
    box(lo, lo + kBar, sill, top);
    box(hi - kBar, hi, sill, top);
    box(lo, hi, sill, sill + kBar);
    box(lo, hi, top - kBar, top);
    box(mid - kBar / 2, mid + kBar / 2, sill, top);
    box(lo, hi, midY - kBar / 2, midY + kBar / 2);
}

void addTable(MeshBuilder& mesh, const dvec3& c) {
    mesh.addBox(c + dvec3(-0.8, 0.72, -0.5), c + dvec3(0.8, 0.77, 0.5));
    for (int i = 0; i < 4; ++i) {
        const double x = i % 2 == 0 ? -0.7 : 0.7;
        const double z = i < 2 ? -0.4 : 0.4;
        mesh.addCylinder(c + dvec3(x, 0.0, z), 0.04, 0.72, kLegSides);
    }
}

void addChair(MeshBuilder& mesh, const dvec3& c, double facing) {
    mesh.addBox(c + dvec3(-0.22, 0.42, -0.22), c + dvec3(0.22, 0.47, 0.22));
    const double back = -0.2 * facing;
    mesh.addBox(c + dvec3(-0.22, 0.47, back - 0.02), c + dvec3(0.22, 0.95, back + 0.02));
    for (int i = 0; i < 4; ++i) {
        const double x = i % 2 == 0 ? -0.18 : 0.18;
        const double z = i < 2 ? -0.18 : 0.18;
        mesh.addCylinder(c + dvec3(x, 0.0, z), 0.025, 0.42, kLegSides);
    }
}

}  // namespace

SceneDesc makeHouse() {
    SceneDesc scene;
    scene.fileName = "house.gltf";
    HouseBuilder house(scene);

    house.node(Ground, "ground").addQuad({-30.0, 0.0, 30.0}, {60.0, 0.0, 0.0}, {0.0, 0.0, -60.0});

    for (int rx = 0; rx < kRoomsX; ++rx) {
        for (int rz = 0; rz < kRoomsZ; ++rz) {
            const std::string room = "room " + std::to_string(rx) + "," + std::to_string(rz);
            const double x0 = -kHalfX + rx * kRoom;
            const double z0 = -kHalfZ + rz * kRoom;
            const dvec3 c{x0 + kRoom / 2, 0.05, z0 + kRoom / 2};
            house.node(Floor, room + " floor")
                .addBox({x0, 0.0, z0}, {x0 + kRoom, 0.05, z0 + kRoom});
            house.node(Rug, room + " rug")
                .addBox(c + dvec3(-1.2, 0.0, -0.9), c + dvec3(1.2, 0.01, 0.9));
            addTable(house.node(TableWood, room + " table"), c);
            for (int k = 0; k < 4; ++k) {
                const double side = k < 2 ? -1.0 : 1.0;
                const double along = k % 2 == 0 ? -0.4 : 0.4;
                addChair(house.node(ChairFabric, room + " chair " + std::to_string(k)),
                         c + dvec3(along, 0.0, 0.75 * side), -side);
            }
            // A shelf against the room's -x wall, its books in three colours (three nodes).
            const dvec3 s{x0 + kWall / 2 + 0.2, 0.05, z0 + 1.0};
            MeshBuilder& shelf = house.node(ShelfWood, room + " shelf");
            shelf.addBox(s + dvec3(-0.2, 0.0, -0.6), s + dvec3(0.2, 1.8, -0.57));
            shelf.addBox(s + dvec3(-0.2, 0.0, 0.57), s + dvec3(0.2, 1.8, 0.6));
            for (int level = 0; level < 4; ++level) {
                const double y = 0.05 + level * 0.45;
                shelf.addBox(s + dvec3(-0.2, y, -0.57), s + dvec3(0.2, y + 0.03, 0.57));
            }
            const Material books[3] = {BookRed, BookBlue, BookGreen};
            for (int colour = 0; colour < 3; ++colour) {
                MeshBuilder& mesh =
                    house.node(books[colour], room + " books " + std::to_string(colour));
                for (int level = 0; level < 3; ++level) {
                    const double y = 0.08 + level * 0.45;
                    for (int b = colour; b < 18; b += 3) {
                        const double z = -0.55 + b * 0.06;
                        const double h = 0.25 + 0.02 * ((b * 7 + level * 3 + rx + rz) % 5);
                        mesh.addBox(s + dvec3(-0.15, y, z), s + dvec3(0.15, y + h, z + 0.05));
                    }
                }
            }
            // A bed in the rooms of the back row, a lamp everywhere.
            if (rz == 0) {
                const dvec3 b{x0 + kRoom - 1.3, 0.05, z0 + 1.2};
                MeshBuilder& frame = house.node(BedFrame, room + " bed");
                frame.addBox(b + dvec3(-1.0, 0.0, -0.8), b + dvec3(1.0, 0.35, 0.8));
                frame.addBox(b + dvec3(0.95, 0.0, -0.8), b + dvec3(1.0, 0.9, 0.8));
                house.node(Linen, room + " mattress")
                    .addBox(b + dvec3(-0.95, 0.35, -0.75), b + dvec3(0.95, 0.55, 0.75));
            }
            const dvec3 l{x0 + kRoom - 0.5, 0.05, z0 + kRoom - 0.5};
            MeshBuilder& lamp = house.node(LampMetal, room + " lamp");
            lamp.addCylinder(l, 0.18, 0.03, 24);
            lamp.addCylinder(l + dvec3(0, 0.03, 0), 0.02, 1.4, 12);
            house.node(LampShade, room + " lamp shade")
                .addCylinder(l + dvec3(0, 1.3, 0), 0.22, 0.3, 24);
        }
    }

    // Exterior walls: one node per room side, each with a window (its own node).
    constexpr double kSill = 0.9;
    constexpr double kTop = 2.2;
    int wallIndex = 0;
    auto exterior = [&](bool alongX, double across, double a) {
        const double b = a + kRoom;
        const double mid = 0.5 * (a + b);
        const std::string name = "exterior wall " + std::to_string(wallIndex++);
        addWall(house.node(ExteriorWall, name), alongX, across, a, b, mid - 0.7, mid + 0.7, kSill,
                kTop);
        addWindow(house.node(WindowFrame, name + " window"), alongX, across, mid - 0.7, mid + 0.7,
                  kSill, kTop);
    };
    for (int rx = 0; rx < kRoomsX; ++rx) {
        exterior(true, -kHalfZ, -kHalfX + rx * kRoom);
        exterior(true, kHalfZ, -kHalfX + rx * kRoom);
    }
    for (int rz = 0; rz < kRoomsZ; ++rz) {
        exterior(false, -kHalfX, -kHalfZ + rz * kRoom);
        exterior(false, kHalfX, -kHalfZ + rz * kRoom);
    }
    // Interior walls: one node per room side, each with a door (its own node, half open).
    int doorIndex = 0;
    auto interior = [&](bool alongX, double across, double a) {
        const double b = a + kRoom;
        const double lo = a + 0.6;
        const std::string name = "interior wall " + std::to_string(doorIndex++);
        addWall(house.node(InteriorWall, name), alongX, across, a, b, lo, lo + 0.9, 0.0, 2.1);
        MeshBuilder& door = house.node(Door, name + " door");
        if (alongX) {
            door.addBox({lo, 0.0, across}, {lo + 0.04, 2.05, across + 0.85});
        } else {
            door.addBox({across, 0.0, lo}, {across + 0.85, 2.05, lo + 0.04});
        }
    };
    for (int rz = 1; rz < kRoomsZ; ++rz) {
        for (int rx = 0; rx < kRoomsX; ++rx) {
            interior(true, -kHalfZ + rz * kRoom, -kHalfX + rx * kRoom);
        }
    }
    for (int rx = 1; rx < kRoomsX; ++rx) {
        for (int rz = 0; rz < kRoomsZ; ++rz) {
            interior(false, -kHalfX + rx * kRoom, -kHalfZ + rz * kRoom);
        }
    }

    // Gable ends: stepped courses of the exterior wall up to the ridge.
    for (int end = 0; end < 2; ++end) {
        const double x = end == 0 ? -kHalfX : kHalfX;
        MeshBuilder& gable = house.node(ExteriorWall, "gable " + std::to_string(end));
        constexpr int kCourses = 12;
        for (int k = 0; k < kCourses; ++k) {
            const double y0 = kHeight + (kRidge - kHeight) * k / kCourses;
            const double y1 = kHeight + (kRidge - kHeight) * (k + 1) / kCourses;
            const double half = kHalfZ * (1.0 - (k + 0.5) / kCourses);
            gable.addBox({x - kWall / 2, y0, -half}, {x + kWall / 2, y1, half});
        }
    }

    // The roof: two slopes, each of kRows rows of tiles, one node per row; rafters under them.
    constexpr int kRows = 16;
    constexpr int kTiles = 36;
    const double run = kHalfZ + kOverhang;
    const double rise = (kRidge - kHeight) * run / kHalfZ;
    const double slope = std::sqrt(run * run + rise * rise);
    for (int side = 0; side < 2; ++side) {
        const double sz = side == 0 ? -1.0 : 1.0;
        // Unit axes of a tile: along the ridge, up the slope (towards the ridge), and out.
        const dvec3 along{1.0, 0.0, 0.0};
        const dvec3 up = glm::normalize(dvec3(0.0, rise, -sz * run));
        const dvec3 across = glm::cross(along, up);  // (along, up, across) is right-handed
        const dvec3 out = across * sz;               // away from the house
        const dvec3 eave{0.0, kRidge - rise, sz * run};
        for (int row = 0; row < kRows; ++row) {
            MeshBuilder& mesh = house.node(
                RoofTile, "roof " + std::to_string(side) + " row " + std::to_string(row));
            const double t = (row + 0.5) / kRows * slope;
            const double width = (2.0 * (kHalfX + kOverhang)) / kTiles;
            for (int tile = 0; tile < kTiles; ++tile) {
                const double x = -kHalfX - kOverhang + (tile + 0.5) * width;
                const dvec3 centre = eave + up * t + along * x + out * 0.06;
                mesh.addOrientedBox(centre, along, up, across,
                                    {0.48 * width, 0.6 * slope / kRows, 0.025});
            }
        }
    }
    for (int r = 0; r <= 8; ++r) {
        const double x = -kHalfX + r * (2.0 * kHalfX / 8);
        MeshBuilder& rafter = house.node(Rafter, "rafter " + std::to_string(r));
        for (int side = 0; side < 2; ++side) {
            const double sz = side == 0 ? -1.0 : 1.0;
            const dvec3 up = glm::normalize(dvec3(0.0, rise, -sz * run));
            const dvec3 eave{x, kRidge - rise, sz * run};
            const dvec3 a0{1.0, 0.0, 0.0};
            const dvec3 a2 = glm::cross(a0, up);
            rafter.addOrientedBox(eave + up * (slope / 2) - a2 * (sz * 0.1), a0, up, a2,
                                  {0.06, slope / 2, 0.08});
        }
    }
    MeshBuilder& chimney = house.node(Chimney, "chimney");
    chimney.addBox({kHalfX - 3.0, 3.0, -1.6}, {kHalfX - 2.2, kRidge + 1.2, -0.8});

    // A fence of posts round the garden, one node per side.
    for (int sideIndex = 0; sideIndex < 4; ++sideIndex) {
        MeshBuilder& fence = house.node(FencePost, "fence " + std::to_string(sideIndex));
        constexpr int kPosts = 24;
        for (int p = 0; p < kPosts; ++p) {
            const double u = -14.0 + 28.0 * p / kPosts;
            const dvec3 base = sideIndex == 0   ? dvec3(u, 0.0, -12.0)
                               : sideIndex == 1 ? dvec3(14.0, 0.0, u)
                               : sideIndex == 2 ? dvec3(-u, 0.0, 12.0)
                                                : dvec3(-14.0, 0.0, -u);
            fence.addCylinder(base, 0.06, 1.1, kLegSides);
        }
    }

    // The camera looks at the house from the garden, the spot light stands high behind it:
    // the house casts a large shadow volume into the fog towards the camera, and the fence
    // posts thin ones.
    scene.camera.eye = {6.0, 6.0, 26.0};
    scene.camera.target = {0.0, 1.5, 0.0};
    scene.camera.yfov = 0.8;
    scene.camera.znear = 0.1;
    scene.camera.zfar = 60.0;

    scene.light.kind = LightKind::Spot;
    scene.light.position = {-14.0, 12.0, -10.0};
    scene.light.target = {1.0, 0.0, 2.0};
    scene.light.color = {1.0, 0.92, 0.8};
    scene.light.intensity = 4000.0;
    scene.light.innerConeAngle = 0.45;
    scene.light.outerConeAngle = 0.6;

    scene.medium = MediumDesc{{0.03, 0.03, 0.03}, {0.008, 0.008, 0.008}, 0.3};
    return scene;
}

}  // namespace vs::scenegen
