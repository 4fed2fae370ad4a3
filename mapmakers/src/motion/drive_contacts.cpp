#include "orienteer/mapmakers/motion/drive_contacts.hpp"

#include "orienteer/mapmakers/truth/interference_checker.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace orienteer::mapmakers {

std::string bodyOfDof(const Dof& dof) {
    const auto dot = dof.fullName.rfind('.');
    return dot == std::string::npos ? dof.fullName : dof.fullName.substr(0, dot);
}

std::vector<DriveContact> driveContacts(const std::vector<DriveEvent>& events,
                                        const Scene& dofScene, const InterferenceChecker* truth) {
    const auto touchingAt = [&](const std::vector<double>& q) {
        std::set<std::pair<std::string, std::string>> now;
        for (const PairReport& pr : truth->check(Configuration{q}).colliding)
            now.insert({pr.a, pr.b});
        return now;
    };
    std::vector<DriveContact> contacts;
    for (const DriveEvent& e : events) {
        if (truth) {
            const auto before = touchingAt(e.from);
            for (const auto& [a, b] : touchingAt(e.q))
                if (!before.count({a, b})) contacts.push_back({e.t, a, b});
        } else if (!e.continuing) {
            std::vector<std::string> bodies;
            for (std::size_t k : e.dofs) {
                if (dofScene.dofs[k].type == DofType::Parameter) continue; // a design, not a body
                const std::string body = bodyOfDof(dofScene.dofs[k]);
                if (std::find(bodies.begin(), bodies.end(), body) == bodies.end())
                    bodies.push_back(body);
            }
            if (bodies.size() == 1) bodies.push_back("obstacle");
            if (bodies.size() >= 2) contacts.push_back({e.t, bodies[0], bodies[1]});
        }
    }
    return contacts;
}

} // namespace orienteer::mapmakers
