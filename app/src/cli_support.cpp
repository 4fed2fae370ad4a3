#include "orienteer/cli/cli_support.hpp"

#include "orienteer/mapmakers/scene/scene_loader.hpp"

#include <algorithm>
#include <charconv>
#include <csignal>
#include <fstream>
#include <map>
#include <sstream>

namespace orienteer::cli {

std::optional<std::string> ParsedArgs::get(const std::string& opt) const {
    auto it = options.find(opt);
    if (it == options.end()) return std::nullopt;
    return it->second;
}

ParsedArgs parseArgs(const Args& args, const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags, const std::string& usage) {
    ParsedArgs out;
    auto contains = [](const std::vector<std::string>& v, const std::string& s) {
        for (const auto& e : v)
            if (e == s) return true;
        return false;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
            std::string name = a, value;
            bool inlineValue = false;
            if (auto eq = a.find('='); eq != std::string::npos) {
                name = a.substr(0, eq);
                value = a.substr(eq + 1);
                inlineValue = true;
            }
            if (contains(valued, name)) {
                if (!inlineValue) {
                    if (i + 1 >= args.size())
                        throw CliError(name + " needs a value (usage: " + usage + ")");
                    value = args[++i];
                }
            } else if (contains(flags, name)) {
                if (inlineValue) throw CliError(name + " takes no value");
            } else {
                throw CliError("unknown option '" + name + "' (usage: " + usage + ")");
            }
            if (out.options.count(name)) throw CliError(name + " given twice");
            out.options[name] = value;
        } else {
            out.positional.push_back(a);
        }
    }
    return out;
}

Scene loadSceneArg(const std::string& path) {
    try {
        return loadScene(path);
    } catch (const SceneError& e) {
        throw CliError(e.what());
    }
}

namespace {
std::string formatShort(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
} // namespace

Scene fixParametersArg(const Scene& scene, const std::string& text) {
    std::map<std::string, double> fixed;
    std::string known;
    for (const Parameter& p : scene.parameters)
        known += (known.empty() ? "param." : ", param.") + p.name;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string::npos) comma = text.size();
        std::string item = text.substr(start, comma - start);
        start = comma + 1;
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos)
            throw CliError("--fix \"" + text + "\": '" + item +
                           "' is not NAME=VALUE (expected e.g. param.w=1.2)");
        std::string name = item.substr(0, eq);
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name.rfind("param.", 0) == 0) name = name.substr(6);
        const auto it = std::find_if(scene.parameters.begin(), scene.parameters.end(),
                                     [&](const Parameter& p) { return p.name == name; });
        if (it == scene.parameters.end())
            throw CliError("--fix \"" + text + "\": unknown parameter '" + item.substr(0, eq) +
                           "' (" +
                           (known.empty() ? std::string("the scene has no design parameters")
                                          : "this scene has: " + known) +
                           ")");
        if (fixed.contains(name))
            throw CliError("--fix \"" + text + "\": param." + name + " is given twice");
        double v = 0;
        try {
            v = parseNumber(item.substr(eq + 1), "param." + name);
        } catch (const ConfigError& e) {
            throw CliError("--fix \"" + text + "\": " + e.what());
        }
        if (v < it->lo || v > it->hi)
            throw CliError("--fix \"" + text + "\": param." + name + "=" + item.substr(eq + 1) +
                           " is outside its range [" + formatShort(it->lo) + ", " +
                           formatShort(it->hi) + "]");
        fixed[name] = v;
        if (comma == text.size()) break;
    }
    try {
        return designAt(scene, fixed);
    } catch (const SceneError& e) {
        throw CliError(e.what());
    }
}

Configuration parseConfigArg(const Scene& scene, const std::string& text,
                             const std::string& option) {
    try {
        return parseConfiguration(scene, text);
    } catch (const ConfigError& e) {
        throw CliError(option + " \"" + text + "\": " + e.what());
    }
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        std::string f =
            line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        while (!f.empty() && (f.front() == ' ' || f.front() == '\t'))
            f.erase(f.begin());
        while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r'))
            f.pop_back();
        fields.push_back(f);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return fields;
}

bool skippable(const std::string& line) {
    for (char c : line) {
        if (c == '#') return true;
        if (c != ' ' && c != '\t' && c != '\r') return false;
    }
    return true;
}

} // namespace

std::vector<Configuration> parseConfigCsv(const Scene& scene, const std::string& text,
                                          const std::string& sourceName) {
    std::istringstream in(text);
    std::string line;
    std::size_t lineNo = 0;
    std::vector<std::size_t> column; // CSV column → DOF index
    bool haveHeader = false;
    std::vector<Configuration> out;
    auto where = [&] { return sourceName + ":" + std::to_string(lineNo) + ": "; };
    while (std::getline(in, line)) {
        ++lineNo;
        if (skippable(line)) continue;
        const auto fields = splitCsv(line);
        if (!haveHeader) {
            std::vector<bool> seen(scene.dimension(), false);
            for (const auto& name : fields) {
                std::size_t i = 0;
                try {
                    i = scene.dofIndex(name);
                } catch (const ConfigError& e) {
                    throw CliError(where() + "header: " + e.what());
                }
                if (seen[i])
                    throw CliError(where() + "header: column " + scene.dofs[i].fullName +
                                   " appears twice");
                seen[i] = true;
                column.push_back(i);
            }
            std::string missing;
            for (std::size_t i = 0; i < seen.size(); ++i)
                if (!seen[i]) missing += (missing.empty() ? "" : ", ") + scene.dofs[i].fullName;
            if (!missing.empty()) throw CliError(where() + "header: missing column " + missing);
            haveHeader = true;
            continue;
        }
        if (fields.size() != column.size())
            throw CliError(where() + "expected " + std::to_string(column.size()) + " values, got " +
                           std::to_string(fields.size()));
        Configuration q;
        q.values.assign(scene.dimension(), 0);
        for (std::size_t c = 0; c < fields.size(); ++c) {
            try {
                q[column[c]] = parseNumber(fields[c], scene.dofs[column[c]].fullName);
            } catch (const ConfigError& e) {
                throw CliError(where() + e.what());
            }
        }
        try {
            wrapInRange(scene, q);
        } catch (const ConfigError& e) {
            throw CliError(where() + e.what());
        }
        out.push_back(std::move(q));
    }
    if (!haveHeader) throw CliError(sourceName + ": empty CSV: expected a header row of DOF names");
    return out;
}

std::vector<Configuration> readConfigCsv(const Scene& scene, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CliError(path + ": cannot open the configurations file");
    std::ostringstream buf;
    buf << in.rdbuf();
    return parseConfigCsv(scene, buf.str(), path);
}

double numberOption(const std::string& option, const std::string& value) {
    try {
        return parseNumber(value, option);
    } catch (const ConfigError& e) {
        throw CliError(e.what());
    }
}

long long integerOption(const std::string& option, const std::string& value, long long min) {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc() || ptr != value.data() + value.size())
        throw CliError(option + ": expected an integer, got '" + value + "'");
    if (v < min)
        throw CliError(option + ": expected at least " + std::to_string(min) + ", got " + value);
    return v;
}

namespace {
std::atomic<bool> gSignalled{false};
extern "C" void onCancelSignal(int) {
    gSignalled.store(true);
}
} // namespace

CancelOnSignal::CancelOnSignal()
    : previousInt_((gSignalled.store(false), std::signal(SIGINT, onCancelSignal))),
      previousTerm_(std::signal(SIGTERM, onCancelSignal)) {}

CancelOnSignal::~CancelOnSignal() {
    std::signal(SIGINT, previousInt_);
    std::signal(SIGTERM, previousTerm_);
}

const std::atomic<bool>* CancelOnSignal::flag() const {
    return &gSignalled;
}

} // namespace orienteer::cli
