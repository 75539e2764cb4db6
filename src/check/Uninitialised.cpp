#include "Uninitialised.h"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <set>
#include <string>

namespace llum::check {

namespace {

using glsl::Block;
using glsl::StageReading;
using glsl::Statement;

// What surely has a value at a point of one function: the variables, or nothing at all
// (unreachable: after a return, discard, break or continue).
struct Assigned {
    std::set<int> vars;
    bool unreachable = false;
};

// Where two paths meet: what both give (an unreachable path gives everything).
Assigned meet(const Assigned& a, const Assigned& b) {
    if (a.unreachable)
        return b;
    if (b.unreachable)
        return a;
    Assigned out;
    std::set_intersection(a.vars.begin(), a.vars.end(), b.vars.begin(), b.vars.end(),
                          std::inserter(out.vars, out.vars.begin()));
    return out;
}

class Walk {
  public:
    Walk(const StageReading& r, const glsl::Function& f, const std::vector<int>& candidates)
        : r_(r), f_(f), candidates_(candidates.begin(), candidates.end()) {
        for (std::size_t b = 0; b < r.blocks.size(); ++b)
            if (r.blocks[b].function == f.name && r.blocks[b].parent >= 0)
                children_[r.blocks[b].parent].push_back(int(b));
    }

    // The first read of each candidate that may find it without a value: (variable, statement).
    std::vector<std::pair<int, int>> run() {
        for (std::size_t b = 0; b < r_.blocks.size(); ++b)
            if (r_.blocks[b].function == f_.name && r_.blocks[b].parent < 0)
                walk(int(b), Assigned{});
        return found_;
    }

  private:
    // A block's items in order: its own statements and the blocks in it.
    std::vector<std::pair<int, bool>> items(int block) const {
        std::vector<std::pair<int, bool>> out; // (index, is a block)
        for (int s : f_.statements)
            if (r_.statements[std::size_t(s)].block == block)
                out.push_back({s, false});
        if (auto c = children_.find(block); c != children_.end())
            for (int b : c->second)
                out.push_back({b, true});
        auto place = [&](const std::pair<int, bool>& i) {
            // A block goes before the statement its first statement is.
            return i.second ? 2 * r_.blocks[std::size_t(i.first)].firstStatement : 2 * i.first + 1;
        };
        std::stable_sort(out.begin(), out.end(),
                         [&](const auto& a, const auto& b) { return place(a) < place(b); });
        return out;
    }

    // Whether a loop surely runs once: `do ... while`, or `for (int i = K; i < N; ...)` with
    // constants where K passes the test.
    bool runsOnce(const Block& b) const {
        if (!b.testFirst)
            return true;
        if (b.test.variable < 0)
            return false;
        double initial = 0.0;
        bool known = false;
        for (int s : f_.statements) {
            const Statement& st = r_.statements[std::size_t(s)];
            if (st.id >= b.firstStatement)
                break;
            if (std::find(st.writes.begin(), st.writes.end(), b.test.variable) == st.writes.end())
                continue;
            known = false;
            const std::size_t eq = st.text.find('=');
            if (st.kind == glsl::StatementKind::Declaration && eq != std::string::npos &&
                st.reads.empty()) {
                char* end = nullptr;
                const std::string value = st.text.substr(eq + 1);
                initial = std::strtod(value.c_str(), &end);
                known = end != value.c_str() &&
                        std::string(end).find_first_not_of(" ;") == std::string::npos;
            }
        }
        glsl::Condition test = b.test;
        test.branch = true;
        return known && test.holdsFor(initial);
    }

    void check(const Assigned& state, int v, int statement) {
        if (!state.unreachable && candidates_.count(v) && !state.vars.count(v) &&
            !reported_.count(v)) {
            reported_.insert(v);
            found_.push_back({v, statement});
        }
    }

    // The first statement in a block or the blocks in it (-1: none).
    int firstIn(int block) const {
        for (const auto& [index, isBlock] : items(block)) {
            const int s = isBlock ? firstIn(index) : index;
            if (s >= 0)
                return s;
        }
        return -1;
    }

    Assigned walk(int block, Assigned state) {
        const Block& b = r_.blocks[std::size_t(block)];
        std::set<int> done;
        for (const auto& [index, isBlock] : items(block)) {
            if (!isBlock) {
                const Statement& st = r_.statements[std::size_t(index)];
                for (int v : st.reads)
                    if (std::find(st.fromConditions.begin(), st.fromConditions.end(), v) ==
                        st.fromConditions.end())
                        check(state, v, index);
                state.vars.insert(st.writes.begin(), st.writes.end());
                continue;
            }
            if (done.count(index))
                continue;
            const Block& c = r_.blocks[std::size_t(index)];
            // The condition is read before either side runs (a loop's test, before its body
            // unless it is a do-while's); named at the first statement inside.
            if (c.testFirst) {
                const int at = firstIn(index);
                for (int v : c.reads)
                    if (at >= 0)
                        check(state, v, at);
            }
            if (c.kind == Block::Kind::Then || c.kind == Block::Kind::Else) {
                // The if's two sides (an if without else: the path around it).
                const Assigned then = walk(index, state);
                Assigned otherwise = state;
                if (auto s = children_.find(block); s != children_.end())
                    for (int o : s->second)
                        if (o != index && r_.blocks[std::size_t(o)].selection == c.selection) {
                            otherwise = walk(o, state);
                            done.insert(o);
                        }
                state = meet(then, otherwise);
            } else if (c.kind == Block::Kind::Loop) {
                const Assigned body = walk(index, state);
                if (runsOnce(c) && !c.jumps && !body.unreachable)
                    state = body;
            } else {
                walk(index, state); // a switch's cases: none is sure to run
            }
        }
        if (b.jumps)
            state.unreachable = true;
        return state;
    }

    const StageReading& r_;
    const glsl::Function& f_;
    std::set<int> candidates_, reported_;
    std::map<int, std::vector<int>> children_;
    std::vector<std::pair<int, int>> found_;
};

} // namespace

void uninitialisedReads(const StageReading& r, const char* file, std::vector<Diagnosis>& out) {
    if (!r.read)
        return;
    for (const glsl::Function& f : r.functions) {
        std::vector<int> candidates;
        for (std::size_t v = 0; v < r.variables.size(); ++v) {
            const glsl::Variable& var = r.variables[v];
            if (var.storage == glsl::Storage::Local && var.function == f.name &&
                var.type.basic == glsl::Type::Basic::Float && var.type.arraySize == 0)
                candidates.push_back(int(v));
        }
        if (candidates.empty())
            continue;
        for (const auto& [v, s] : Walk(r, f, candidates).run()) {
            const glsl::Variable& var = r.variables[std::size_t(v)];
            const Statement& st = r.statements[std::size_t(s)];
            out.push_back({"uninitialised-variable", 0.95,
                           std::string(file[0] == 'v' ? "vert:" : "frag:") +
                               std::to_string(st.line) + ": " + st.text + ": " + var.name +
                               " is read before it surely has a value (its value is whatever "
                               "the driver leaves there): give it one where it is declared, " +
                               var.name + " = " + var.type.name + "(0.0)",
                           file, st.line});
        }
    }
}

} // namespace llum::check
