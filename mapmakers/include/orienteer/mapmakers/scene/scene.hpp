#pragma once
// The scene model of docs/scene-format.md: workspace, obstacles, nomads with DOFs, manipulators
// with joints. Produced by loadScene()/parseScene() (scene_loader.hpp) and immutable afterwards;
// safe to share between threads.
#include "orienteer/mapmakers/scene/shape.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace orienteer::mapmakers {

/// A fixed body (obstacle). Its shape is in world coordinates; the solid that collides is
/// shape ∩ workspace box (docs/scene-format.md "Workspace"), see body_sets.hpp.
struct Body {
    std::string name;
    Shape shape;
};

/// Parameter: a design parameter (docs/scene-format.md "Design parameters", thesis §9.7), a
/// dimension of the C-space that moves no body but changes the shapes; never periodic.
enum class DofType { Translate, Rotate, Parameter };

/// One degree of freedom of the C-space. For a manipulator link the DOF is the link's joint:
/// revolute and continuous → Rotate, prismatic → Translate; its name is the link's name.
struct Dof {
    std::string name;     ///< bare name ("x", "l1")
    std::string fullName; ///< "body.dof" ("slider.x", "arm.l1")
    DofType type = DofType::Translate;
    /// A nomad DOF's axis. For a link: its joint's axis when that is a coordinate axis, else the
    /// coordinate axis nearest it (a label for listings and map files only; the joint's own
    /// Joint::axis vector poses the link).
    Axis axis = Axis::X;
    double lo = 0, hi = 0; ///< range, lo ≤ hi
    /// A rotate DOF that wraps round (docs/scene-format.md "Periodic DOFs"): its range spans a
    /// full turn and the file did not say `"periodic": false`. Its values are taken modulo 2π
    /// and segments turn it the short way round (periodic.hpp).
    bool periodic = false;
    /// A nomad's rotate DOF turns the body about this point of the body's own frame
    /// (docs/scene-format.md "Pivots"; thesis Fig. 5.18): its factor of R becomes
    /// Trans(pivot) R_axis(q) Trans(−pivot). Zero (the frame's origin) unless the file gives one.
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    bool contains(double v) const { return v >= lo && v <= hi; }
};

struct Nomad {
    std::string name;
    Shape shape; ///< in the nomad's frame
    std::vector<Dof> dofs;
    std::vector<double> initial;             ///< one value per dof (missing in the file: 0 clamped)
    std::optional<std::vector<double>> goal; ///< "goal", same form as initial, when given
};

/// Continuous is a revolute joint without limits (docs/scene-format.md "Manipulators"): it
/// turns like a revolute one over [−π, π] and Joint::continuous says the range wraps. Fixed
/// joins a link rigidly to the one before it (or to the base): it has no DOF. Only URDF
/// manipulators have fixed links (their root link, which carries the robot's base geometry).
enum class JointType { Revolute, Prismatic, Fixed };

struct Joint {
    JointType type = JointType::Revolute;
    /// Unit axis: revolute J(q) = rotation by q about it (right-handed), prismatic J(q) =
    /// Trans(q axis). A file's "x" | "y" | "z" is the unit vector itself.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    bool continuous = false; ///< "type": "continuous" (revolute, no limits, range [−π, π])
    double lo = 0, hi = 0;
    /// The coordinate axis when `axis` is exactly e_x, e_y or e_z; nullopt otherwise.
    std::optional<Axis> coordinateAxis() const;
    /// "x", "y", "z", or the vector as "[ax, ay, az]".
    std::string axisLabel() const;
};

struct Link {
    std::string name;
    Shape shape;                                    ///< in the link's frame F_i
    Eigen::Vector3d next = Eigen::Vector3d::Zero(); ///< offset of the next joint in F_i
    /// The fixed transform O_i = Trans(originTranslate) R_1(a_1) … R_k(a_k) applied before the
    /// joint, F_i = F_(i−1) Trans(next_(i−1)) O_i J_i(q_i), the rotations in listed order (as a
    /// shape transform's). Identity unless the file gives "origin". Kept as axis rotations, not
    /// a matrix, so pose chains can merge a constant turn about z with a z joint (§8.3).
    Eigen::Vector3d originTranslate = Eigen::Vector3d::Zero();
    std::vector<kernel::AxisRotation<double>> originRotate;
    Joint joint;
    bool hasOrigin() const { return !originTranslate.isZero(0) || !originRotate.empty(); }
    /// R_1(a_1) … R_k(a_k).
    Eigen::Matrix3d originRotation() const;
};

enum class SelfCollision { All, NonAdjacent, None };

struct Manipulator {
    std::string name;
    Eigen::Vector3d base = Eigen::Vector3d::Zero();
    std::vector<Link> links;
    SelfCollision selfCollision = SelfCollision::NonAdjacent;
    std::vector<double> initial; ///< one value per DOF (optional "initial" object; 0 clamped)
    std::optional<std::vector<double>> goal; ///< "goal", same form as initial, when given
    /// URDF manipulators: sides of the polytopes that stand for their cylinders and spheres in
    /// the analytic mapmaker ("polygonise"); 0 for manipulators given link by link.
    int polygonise = 0;
    std::string urdf; ///< the URDF file it was read from ("" when given link by link)

    /// Links that move (every joint but a fixed one): one DOF each, in link order.
    std::size_t dofCount() const;
};

/// A design parameter (docs/scene-format.md "Design parameters"): shapes may hold affine
/// expressions of it; its map dimension is `param.<name>`, after every DOF.
struct Parameter {
    std::string name;
    double lo = 0, hi = 0; ///< range, lo < hi
    double value = 0;      ///< the initial design ("value"; missing: 0 clamped into the range)
};

/// Where a DOF of the C-space comes from.
struct DofRef {
    enum class Owner { Nomad, Manipulator, Parameter } owner = Owner::Nomad;
    std::size_t body = 0; ///< index into Scene::nomads, Scene::manipulators or Scene::parameters
    std::size_t index =
        0; ///< index into the nomad's dofs or the manipulator's DOFs (its moving links)
};

/// A moving body: a nomad, or one link of a manipulator.
struct MovingRef {
    enum class Owner { Nomad, Manipulator } owner = Owner::Nomad;
    std::size_t body = 0;
    std::size_t link = 0; ///< link index for manipulators, 0 for nomads
};

/// The scene's "mapmaker" settings (docs/scene-format.md), as given. Plain strings, so that the
/// JSON library stays inside the loader and whoever includes scene.hpp does not compile it.
struct MapmakerSettings {
    std::optional<std::string> method; ///< "method" when it is given as a string
    std::string json = "{}";           ///< the whole object, compact JSON (for `cspace info`)
};

struct Scene {
    std::string name;
    int dims = 2;                                                                     ///< 2 or 3
    Eigen::Vector3d boxLo = Eigen::Vector3d::Zero(), boxHi = Eigen::Vector3d::Zero(); ///< workspace
    std::vector<Body> obstacles;
    std::vector<Nomad> nomads;
    std::vector<Manipulator> manipulators;
    MapmakerSettings mapmaker;
    /// Design parameters in file order; their dimensions follow every DOF in `dofs`. The shapes
    /// above are the design at each parameter's `value`; designAt() (scene_loader.hpp) poses
    /// others.
    std::vector<Parameter> parameters;
    /// The JSON text the scene was parsed from, kept when it has parameters (designAt()
    /// re-reads it with other values); "" otherwise.
    std::string sourceText;
    /// Parameters fixed by designAt(), name → value (they are no longer dimensions).
    std::map<std::string, double> fixedParameters;
    std::string path;        ///< file it was loaded from ("" when parsed from text)
    std::string contentHash; ///< 16 hex digits, FNV-1a 64 of the canonical (sorted, compact) JSON
    /// What the loader did to the file's meshes (repairs, decomposition, hulls), one line each,
    /// prefixed by the JSON path and the mesh file; `cspace info` and `cspace map` print them.
    std::vector<std::string> notes;

    /// Every DOF in C-space order (docs/scene-format.md "Configuration names"): nomads first (their
    /// dofs in file order), then manipulators (their links in order), then the design parameters
    /// (DofType::Parameter, `param.<name>`). Built by the loader.
    std::vector<Dof> dofs;
    std::vector<DofRef> dofRefs; ///< parallel to dofs

    std::size_t dimension() const { return dofs.size(); }
    /// Index in `dofs` of the first design parameter (= dofs.size() without parameters).
    std::size_t firstParameter() const { return dofs.size() - parameters.size(); }
    /// Index of a DOF by full name, or by bare name when only one DOF has it.
    /// Throws ConfigError for an unknown or ambiguous name.
    std::size_t dofIndex(const std::string& name) const;
    /// Every moving body: nomads in order, then each manipulator's links in order.
    std::vector<MovingRef> movingBodies() const;
    /// Name of a moving body: the nomad's name, or "arm.l1" for a link.
    std::string movingName(const MovingRef& ref) const;
    const Shape& movingShape(const MovingRef& ref) const;
    /// Largest extent of the workspace box (the scene's length scale).
    double size() const;
    /// True when a mesh of some body was replaced in part by convex hulls: every map of the
    /// scene is then conservative (it may call safe configurations prohibited), not precise.
    bool hasConservativeGeometry() const;
    /// True when some nomad or manipulator has a goal.
    bool hasGoal() const;
    /// The goal configuration in C-space order: each body's goal, or its initial values when it
    /// has none. Only meaningful when hasGoal().
    std::vector<double> goalValues() const;
};

} // namespace orienteer::mapmakers
