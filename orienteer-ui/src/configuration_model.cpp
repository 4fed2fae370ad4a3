#include "orienteer/ui/configuration_model.hpp"

#include "orienteer/mapmakers/periodic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orienteer::ui {

namespace mm = orienteer::mapmakers;

// Every step is the short-way segment (docs/scene-format.md "Periodic DOFs"): a periodic DOF
// turns the short way round, across its seam if need be; t is the parameter of that segment.
mm::Configuration ConfigurationModel::along(const mm::Configuration& a, const mm::Configuration& b,
                                            double t) const {
    return mm::Configuration{mm::shortWayPoint(scene_.dofs, a.values, b.values, t)};
}

ConfigurationModel::ConfigurationModel(mm::Scene scene, QObject* parent)
    : QObject(parent), scene_(std::move(scene)), q_(mm::initialConfiguration(scene_)) {
    try {
        checker_ = std::make_unique<mm::InterferenceChecker>(scene_);
    } catch (const mm::CheckerError& e) {
        checkerError_ = e.what();
    }
    moveTo(q_);
}

ConfigurationModel::~ConfigurationModel() = default;

std::string ConfigurationModel::classificationSource() const {
    if (map_) return "map " + map_->method();
    if (checker_) return "direct interference test — no map";
    return "no map, and no interference test: " + checkerError_;
}

void ConfigurationModel::setMap(std::shared_ptr<const mm::CSpaceMap> map) {
    if (map && map->dofCount() != scene_.dimension())
        throw std::invalid_argument("the map has " + std::to_string(map->dofCount()) +
                                    " DOFs but the scene has " +
                                    std::to_string(scene_.dimension()));
    map_ = std::move(map);
    if (!map_ && actSolid_) {
        actSolid_ = false;
        emit actSolidChanged(false);
    }
    emit mapChanged();
    moveTo(q_);
}

void ConfigurationModel::setScene(mm::Scene scene, std::shared_ptr<const mm::CSpaceMap> map) {
    if (scene.dimension() != scene_.dimension())
        throw std::invalid_argument("an edited scene must keep the DOFs of the scene it edits");
    scene_ = std::move(scene);
    checker_.reset();
    checkerError_.clear();
    try {
        checker_ = std::make_unique<mm::InterferenceChecker>(scene_);
    } catch (const mm::CheckerError& e) {
        checkerError_ = e.what();
    }
    setMap(std::move(map)); // emits mapChanged and, through moveTo, configurationChanged
}

void ConfigurationModel::setActSolid(bool on) {
    on = on && actSolidAvailable();
    if (on == actSolid_) return;
    actSolid_ = on;
    emit actSolidChanged(on);
}

mm::Classification ConfigurationModel::classify(const mm::Configuration& q) const {
    if (map_) return map_->classify(q.values);
    if (checker_) return checker_->classify(q);
    throw std::runtime_error(classificationSource());
}

mm::Configuration ConfigurationModel::clamped(const mm::Configuration& q) const {
    if (q.size() != scene_.dimension())
        throw std::invalid_argument("configuration of " + std::to_string(q.size()) +
                                    " values for a scene of " + std::to_string(scene_.dimension()) +
                                    " DOFs");
    mm::Configuration c = q;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const mm::Dof& d = scene_.dofs[i];
        c[i] = mm::wraps(d) ? mm::wrapValue(d, c[i]) : std::clamp(c[i], d.lo, d.hi);
    }
    return c;
}

void ConfigurationModel::moveTo(const mm::Configuration& q) {
    q_ = q;
    if (checker_) report_ = checker_->check(q_);
    if (map_)
        classification_ = map_->classify(q_.values);
    else if (report_)
        classification_ = report_->classification;
    emit configurationChanged();
}

MoveOutcome ConfigurationModel::requestMove(const mm::Configuration& requested) {
    const mm::Configuration to = clamped(requested);
    if (!actSolid_ || !map_) {
        moveTo(to);
        return {};
    }
    return solidMove(to);
}

void ConfigurationModel::reset() {
    moveTo(mm::initialConfiguration(scene_));
}

void ConfigurationModel::placeAt(const mm::Configuration& q) {
    moveTo(clamped(q));
}

MoveOutcome ConfigurationModel::solidMove(const mm::Configuration& to) {
    const mm::Configuration from = q_;
    const double length = mm::shortWayLength(scene_.dofs, from.values, to.values);
    if (length == 0) return {};
    if (classification_ == mm::Classification::Prohibited) {
        // Inside an obstacle there is no contact to stop at: judge the target alone (the
        // thesis' act-solid rule), so the user can step out.
        if (map_->classify(to.values) == mm::Classification::Prohibited)
            return {MoveOutcome::Kind::Refused, 0};
        moveTo(to);
        return {};
    }
    if (classification_ == mm::Classification::Contact) {
        // In contact the bodies may slide along it or leave it: only entering the prohibited
        // region stops them. A "stop" closer than `negligible` is no move at all (the step
        // pushes straight in).
        if (map_->contactMeaning() == mm::ContactMeaning::Surface) {
            const mm::TraceResult hit =
                mm::traceProhibitedShortWay(*map_, scene_.dofs, from.values, to.values);
            if (hit.classification == mm::Classification::Safe && hit.t >= 1) {
                moveTo(to);
                return {};
            }
            const double t = settle(from, to, std::clamp(hit.t, 0.0, 1.0));
            const double negligible = 1e-7 * scene_.size();
            if (t * length <= negligible) return {MoveOutcome::Kind::Refused, 0};
            moveTo(along(from, to, t));
            return {MoveOutcome::Kind::Stopped, t};
        }
        // Contact means undecided (cell trees): probe just past the start, and just before it.
        const double eps = std::min(1.0, 1e-7 * scene_.size() / length);
        const mm::Configuration probe = along(from, to, eps);
        const mm::Classification ahead = map_->classify(probe.values);
        if (ahead == mm::Classification::Prohibited) return {MoveOutcome::Kind::Refused, 0};
        if (ahead == mm::Classification::Contact) {
            // Free just behind: the bodies touch the non-safe region's boundary and the step
            // goes into it. Not free behind either: they are inside an unknown region the map
            // cannot guide through, so the target alone is judged (as from a prohibited start).
            if (map_->classify(clamped(along(from, to, -eps)).values) == mm::Classification::Safe ||
                map_->classify(to.values) == mm::Classification::Prohibited)
                return {MoveOutcome::Kind::Refused, 0};
            moveTo(to);
            return {};
        }
        // Leaving: trace from the probe, stopping at the next contact.
        const mm::TraceResult hit = mm::traceShortWay(*map_, scene_.dofs, probe.values, to.values);
        if (hit.classification == mm::Classification::Safe && hit.t >= 1) {
            moveTo(to);
            return {};
        }
        const double t = settle(probe, to, std::clamp(hit.t, 0.0, 1.0));
        moveTo(along(probe, to, t));
        return {MoveOutcome::Kind::Stopped, eps + (1 - eps) * t};
    }
    const mm::TraceResult hit = mm::traceShortWay(*map_, scene_.dofs, from.values, to.values);
    if (hit.classification == mm::Classification::Safe && hit.t >= 1) {
        moveTo(to);
        return {};
    }
    const double t = settle(from, to, std::clamp(hit.t, 0.0, 1.0));
    if (t <= 0) return {MoveOutcome::Kind::Refused, 0};
    moveTo(along(from, to, t));
    return {MoveOutcome::Kind::Stopped, t};
}

double ConfigurationModel::settle(const mm::Configuration& origin, const mm::Configuration& to,
                                  double t) const {
    // Should rounding put the stop inside, back off towards the origin until the map agrees it
    // is not prohibited.
    double back = 1e-12;
    for (int i = 0; i < 60; ++i) {
        if (map_->classify(along(origin, to, t).values) != mm::Classification::Prohibited) break;
        t = std::max(0.0, t - back);
        back *= 2;
    }
    // And should rounding leave it just short of the contact, creep on into the contact (never
    // into the obstacle): the bodies are meant to touch.
    double creep = 1e-14;
    for (int i = 0; i < 24 && t < 1; ++i) {
        if (map_->classify(along(origin, to, t).values) != mm::Classification::Safe) break;
        const double next = std::min(1.0, t + creep);
        if (map_->classify(along(origin, to, next).values) == mm::Classification::Prohibited) break;
        t = next;
        creep *= 2;
    }
    return t;
}

} // namespace orienteer::ui
