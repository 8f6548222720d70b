#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"

namespace bench {

/// The instance families the generator draws, after the shared ones.
/// Warehouse is not one of them (not in allInstanceKinds(), so `generate-set` keeps its five by
/// default); parseInstanceKind knows it.
enum class InstanceKind { Open, Rooms, LowClutter, MediumClutter, HighClutter, Warehouse };

const char* toString(InstanceKind kind);
/// "open", "rooms", "low_clutter", "medium_clutter", "high_clutter", "warehouse"; false for
/// anything else.
bool parseInstanceKind(const std::string& text, InstanceKind& out);
/// The five kinds of the shared families (not warehouse).
const std::vector<InstanceKind>& allInstanceKinds();

/// A warehouse-like map of side `size` (at least 20 m), for disks of radius 0.4: double-sided
/// racks 8 x 2.4 m (a spine and four teeth; between the teeth, three pockets 1.3 m wide and
/// 1.1 m deep on each face) in rows with 3.2 m aisles between them and 3 m cross-aisles between
/// columns, a 3 m margin to the left, right and top borders, and along the bottom border a wall
/// 1.1 m high with a station pocket every 2 m and a 3.4 m free band above it. A robot in a
/// pocket is out of the aisle: robots pass it.
struct WarehouseLayout {
  std::vector<cipher::Box> racks;  ///< the rack and wall boxes
  /// Where tasks are: in every pocket (racks and stations), 0.55 m from its back wall.
  std::vector<Eigen::Vector2d> taskSpots;
};
/// Throws std::invalid_argument when `size` is below 20.
WarehouseLayout warehouseLayout(int size);

/// The robots an instance gets (bench/README.md, "Fleets").
enum class Fleet {
  Sphere,            ///< unicycle_first_order_0_sphere (disk 0.4): the default
  BoxUnicycle,       ///< unicycle_first_order_0 (box 0.5 x 0.25)
  Car,               ///< car_first_order_0
  SecondOrder,       ///< unicycle_second_order_0
  DoubleIntegrator,  ///< double_integrator_0
  SingleIntegrator,  ///< single_integrator_0
  Hetero,            ///< six built-in types, round robin in a seeded order
  LargeDisk,         ///< row large_disk: like the sphere, radius 1.0
  SmallDisk,         ///< row small_disk: like the sphere, radius 0.1
  Fast,              ///< row fast_disk: like the sphere, v_max 1.5, w_max 1.5
  Tugger,            ///< row tugger: like unicycle_first_order_0, size [1.2, 0.7]
  Trailer,           ///< car_first_order_with_1_trailers_0 (car + trailer), trailer_yaw = yaw
};

/// "sphere", "box_unicycle", "car", "second_order", "double_integrator", "single_integrator",
/// "hetero", "large_disk", "small_disk", "fast", "tugger", "trailer".
const char* toString(Fleet fleet);
/// One of the names above; false for anything else.
bool parseFleet(const std::string& text, Fleet& out);
const std::vector<Fleet>& allFleets();

/// What a fleet puts into an instance file.
struct FleetSpec {
  /// The `robot_types` rows the instance carries (empty for built-in types only).
  std::vector<cipher::RobotTypeRow> rows;
  /// The type names the robots take, in turn (robot i: types[i % types.size()]).
  std::vector<std::string> types;
  /// Whether `types` is shuffled per instance (seeded) before the robots take them in turn.
  bool shuffled = false;
};
FleetSpec fleetSpec(Fleet fleet);

/// The types of a fleet, resolved (custom rows first), in the order of FleetSpec::types.
std::vector<cipher::RobotTypePtr> fleetTypes(const FleetSpec& spec);
/// The largest bounding radius of the fleet's types: what starts and goals keep clear with.
double fleetRadius(const FleetSpec& spec);

/// No draw gave a valid instance (e.g. too many robots for the free space).
class GenerationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GeneratorOptions {
  InstanceKind kind = InstanceKind::Rooms;
  int size = 100;    ///< square workspace [0, size]^2
  int robots = 128;  ///< number of robots
  std::uint64_t seed = 1;
  Fleet fleet = Fleet::Sphere;  ///< their types
  int maxAttempts = 200;        ///< draws tried before giving up
};

/// Draws an instance and returns its file text (cipher::formatInstance). The same options give
/// byte-identical text. Obstacles: none (open); four walls from the middle of each border leaving
/// four rooms joined around the centre (rooms); five square boxes with side 8 / 16 / 24 % of the
/// workspace at random places, apart from each other (clutter). Starts and goals are drawn in the
/// largest connected component of the free space of a fine occupancy grid (so every goal is
/// reachable from its start), clear of the boxes and borders by the radius plus a margin, and
/// apart from every other start (goal) by twice the radius plus a margin; the radius is the
/// fleet's largest bounding radius, and the free component is computed for it. States have each
/// type's length: yaw (where the type has one) random, a trailer's yaw equal to it (not
/// jack-knifed), velocities zero. The text is read back
/// with cipher::parseInstance and checked with cipher::checkProblem; a draw that fails is
/// redrawn. Throws std::invalid_argument for bad options and GenerationError when no draw
/// succeeds.
std::string generateInstance(const GeneratorOptions& options);

/// Box clutter of the crowded families: none, or squares covering 8 % (light) or 16 % (heavy) of
/// the workspace.
enum class Clutter { None, Light, Heavy };

/// "none", "light", "heavy".
const char* toString(Clutter clutter);
/// One of the names above; false for anything else.
bool parseClutter(const std::string& text, Clutter& out);
const std::vector<Clutter>& allClutters();
/// The share of the workspace the boxes cover: 0, 0.08 or 0.16.
double clutterCoverage(Clutter clutter);

/// The densest crowded instance the generator draws: robot disk area / free area.
constexpr double kMaxCrowdedDensity = 0.10;

struct CrowdedOptions {
  /// Side of the square workspace (m); 0: derived from robots, radius, density and clutter.
  double size = 0.0;
  int robots = 100;
  double radius = 0.4;    ///< disk radius (m); 0.4 is the built-in unicycle_first_order_0_sphere
  double density = 0.08;  ///< total robot disk area / free area, in (0, 0.10]; used when size is 0
  Clutter clutter = Clutter::None;
  /// A built-in robot type for every robot instead of a disk of `radius` (its bounding radius is
  /// then the radius: set `radius` to it, crowdedSide and the density use it); states at rest,
  /// a random heading where the type has one.
  std::string type;
  std::uint64_t seed = 1;
  int maxAttempts = 200;  ///< draws tried before giving up
};

/// The workspace side the options give: `size` when set, else the side at which the robots'
/// disks cover `density` of the free area (rounded up to 0.01 m). Throws std::invalid_argument
/// for bad options (including a density above kMaxCrowdedDensity either way).
double crowdedSide(const CrowdedOptions& options);

/// Total robot footprint area (bounding disks) / (workspace area - obstacle area), for problems
/// whose boxes lie inside the workspace and do not overlap (as the crowded generator draws them).
double crowdedDensity(const cipher::Problem& problem);

/// Draws a crowded instance and returns its file text: a square workspace of side
/// crowdedSide(options), square boxes covering clutterCoverage() of it on a jittered grid (each box
/// in its own cell, boxes at least 2 (radius + margin) + 0.4 m apart and half that from the
/// borders, so the free space stays connected), and disks of the radius (the built-in sphere
/// type for 0.4, else a `crowded_disk` robot_types row) with starts and goals drawn uniformly in
/// the largest connected free component as generateInstance draws them. The same options give
/// byte-identical text. Throws std::invalid_argument for bad options and GenerationError when no
/// draw succeeds.
std::string generateCrowdedInstance(const CrowdedOptions& options);

/// Small coordination puzzles for unicycle_first_order_0_sphere disks (bench/README.md).
enum class PuzzleKind { CorridorAlcove, ParkedRobot, Window, DoorSwap, Roundabout, Forest };

/// "corridor_alcove", "parked_robot", "window", "door_swap", "roundabout", "forest".
const char* toString(PuzzleKind kind);
/// One of the names above; false for anything else.
bool parsePuzzleKind(const std::string& text, PuzzleKind& out);
const std::vector<PuzzleKind>& allPuzzleKinds();

struct PuzzleOptions {
  PuzzleKind kind = PuzzleKind::CorridorAlcove;
  std::uint64_t seed = 1;
};

/// Draws a puzzle of the kind and returns its file text. The seed varies the lengths (about
/// +-10 %), positions, robot counts where the kind allows, a mirror of the map and the robots'
/// order; every kind keeps its defining structure and is feasible for 0.4 m disks (passages at
/// least 1.05 m wide, pockets deep enough to hold a robot clear of the corridor). Every start and
/// goal keeps 0.5 m from boxes and borders, starts (goals) keep 0.9 m from each other, and the
/// text reads back through cipher::parseInstance and cipher::checkProblem. The same options give
/// byte-identical text.
std::string generatePuzzle(const PuzzleOptions& options);

}  // namespace bench
