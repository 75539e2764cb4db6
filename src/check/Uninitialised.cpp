#include "Uninitialised.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <iterator>
#include <map>
#include <optional>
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
    Walk(const StageReading& r, const glsl::Function& f, const std::vector<int>& candidates,
         const std::string& source)
        : r_(r), f_(f), source_(source), candidates_(candidates.begin(), candidates.end()) {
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

    // The value a loop's variable starts with (`for (int i = K; ...)`, K a constant), if known.
    // The loop's variable: its simple test's, else the one its header declares (`int i = 0`
    // just before it) and its test or step reads (`i < numFocus`).
    int loopVariable(const Block& b) const {
        if (b.test.variable >= 0)
            return b.test.variable;
        const Statement* before = nullptr;
        for (int s : f_.statements)
            if (r_.statements[std::size_t(s)].id < b.firstStatement)
                before = &r_.statements[std::size_t(s)];
        if (before && before->kind == glsl::StatementKind::Declaration &&
            before->writes.size() == 1 &&
            std::find(b.reads.begin(), b.reads.end(), before->writes.front()) != b.reads.end())
            return before->writes.front();
        return -1;
    }

    std::optional<double> initialValue(const Block& b) const {
        const int variable = loopVariable(b);
        if (variable < 0)
            return std::nullopt;
        std::optional<double> initial;
        for (int s : f_.statements) {
            const Statement& st = r_.statements[std::size_t(s)];
            if (st.id >= b.firstStatement)
                break;
            if (std::find(st.writes.begin(), st.writes.end(), variable) == st.writes.end())
                continue;
            initial.reset();
            const std::size_t eq = st.text.find('=');
            if (st.kind == glsl::StatementKind::Declaration && eq != std::string::npos &&
                st.reads.empty()) {
                char* end = nullptr;
                const std::string value = st.text.substr(eq + 1);
                const double x = std::strtod(value.c_str(), &end);
                if (end != value.c_str() &&
                    std::string(end).find_first_not_of(" ;") == std::string::npos)
                    initial = x;
            }
        }
        return initial;
    }

    // Whether a loop surely runs once: `do ... while`, or `for (int i = K; i < N; ...)` with
    // constants where K passes the test.
    bool runsOnce(const Block& b) const {
        if (!b.testFirst)
            return true;
        const std::optional<double> initial = initialValue(b);
        glsl::Condition test = b.test;
        test.branch = true;
        return initial && b.test.variable >= 0 && test.holdsFor(*initial);
    }

    // Under the values known on this turn of the loops around it (the first turn's `i`),
    // whether the side of an if that `block` is runs: unknown unless its condition reads one
    // such variable alone and is simple (`i == 0`).
    std::optional<bool> decided(int block) const {
        const Block& b = r_.blocks[std::size_t(block)];
        if (b.reads.size() != 1 || !known_.count(b.reads.front()))
            return std::nullopt;
        // The condition of this if is the innermost one of a statement directly in it.
        for (int s : f_.statements) {
            const Statement& st = r_.statements[std::size_t(s)];
            if (st.block != block || st.conditions.empty())
                continue;
            const glsl::Condition& c = st.conditions.back();
            if (c.variable != b.reads.front())
                return std::nullopt;
            return c.holdsFor(known_.at(c.variable));
        }
        return std::nullopt;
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

    // A loop: its first turn with its variable's first value known (the ifs on it decided),
    // then a later turn from what the first gave; after it, the first turn's values where it
    // surely runs.
    Assigned loop(int index, const Assigned& state) {
        const Block& c = r_.blocks[std::size_t(index)];
        const std::optional<double> initial = c.testFirst ? initialValue(c) : std::nullopt;
        const int variable = loopVariable(c);
        if (initial)
            known_[variable] = *initial;
        const Assigned first = walk(index, state);
        known_.erase(variable);
        if (initial && !first.unreachable)
            walk(index, first); // the turns after: what the first did not take
        return runsOnce(c) && !c.jumps && !first.unreachable ? first : state;
    }

    // The words between two bytes of the source: case labels, break, return.
    std::vector<std::string> words(std::size_t from, std::size_t to) const {
        std::vector<std::string> out;
        to = std::min(to, source_.size());
        for (std::size_t i = from; i < to;) {
            if (std::isalpha(static_cast<unsigned char>(source_[i])) || source_[i] == '_') {
                std::size_t j = i;
                while (j < to &&
                       (std::isalnum(static_cast<unsigned char>(source_[j])) || source_[j] == '_'))
                    ++j;
                out.push_back(source_.substr(i, j - i));
                i = j;
            } else {
                ++i;
            }
        }
        return out;
    }

    // The bytes a statement or a block (its statements, the blocks in it) spans.
    std::pair<std::size_t, std::size_t> span(int index, bool isBlock) const {
        if (!isBlock) {
            const Statement& st = r_.statements[std::size_t(index)];
            return {st.begin, st.end};
        }
        std::pair<std::size_t, std::size_t> out{std::string::npos, 0};
        for (const auto& [i, b] : items(index)) {
            const auto s = span(i, b);
            out.first = std::min(out.first, s.first);
            out.second = std::max(out.second, s.second);
        }
        return out;
    }

    // A switch, read in order: a case label lets the switch's entry in (beside what falls
    // through from above), a break takes what flows to after the switch, a return or a
    // discard ends it; without `default`, the path that takes no case goes around. Without
    // the source (or a jump under a condition inside a case), no case is sure to run.
    Assigned cases(int index, const Assigned& state) {
        const std::vector<std::pair<int, bool>> list = items(index);
        bool placed = !source_.empty() && !list.empty();
        for (const auto& [i, b] : list)
            placed = placed && !(b && r_.blocks[std::size_t(i)].jumps);
        std::size_t from = std::string::npos;
        if (placed) {
            from = source_.rfind("switch", span(list.front().first, list.front().second).first);
            placed = from != std::string::npos;
        }
        if (!placed) {
            for (const auto& [i, b] : list) // walked once, nothing sure
                if (b)
                    walk(i, state);
            return state;
        }
        from += 6;
        Assigned flowing, after;
        flowing.unreachable = after.unreachable = true; // meet's identity
        bool hasDefault = false;
        auto words_ = [&](std::size_t to) {
            for (const std::string& w : words(from, to)) {
                if (w == "case" || w == "default") {
                    hasDefault = hasDefault || w == "default";
                    flowing = meet(flowing, state);
                } else if (w == "break") {
                    after = meet(after, flowing);
                    flowing = Assigned{{}, true};
                } else if (w == "return" || w == "discard" || w == "continue") {
                    flowing = Assigned{{}, true};
                }
            }
        };
        for (std::size_t k = 0; k < list.size(); ++k) {
            const auto [i, isBlock] = list[k];
            const auto at = span(i, isBlock);
            if (at.first == std::string::npos || at.first < from) {
                walk(index, state); // not in order: as without the source
                return state;
            }
            words_(at.first);
            from = at.second;
            if (flowing.unreachable)
                continue; // after a break, before the next label: never runs
            // An if and its else, next to each other: what both sides give.
            const Block* side = isBlock ? &r_.blocks[std::size_t(i)] : nullptr;
            if (side && side->kind == Block::Kind::Then && k + 1 < list.size() &&
                list[k + 1].second &&
                r_.blocks[std::size_t(list[k + 1].first)].selection == side->selection) {
                const auto next = span(list[k + 1].first, true);
                words_(next.first); // `else` alone
                flowing = meet(walk(i, flowing), walk(list[k + 1].first, flowing));
                from = next.second;
                ++k;
                continue;
            }
            flowing = step(i, isBlock, flowing);
        }
        // Up to the switch's closing brace.
        std::size_t end = from;
        for (int depth = 0; end < source_.size(); ++end) {
            if (source_[end] == '{')
                ++depth;
            else if (source_[end] == '}' && depth-- == 0)
                break;
        }
        words_(end);
        after = meet(after, flowing);
        if (!hasDefault)
            after = meet(after, state);
        return after;
    }

    // One item of a switch: a statement, or a block (an if's sides, a loop) with its own rules.
    Assigned step(int index, bool isBlock, Assigned state) {
        if (!isBlock) {
            const Statement& st = r_.statements[std::size_t(index)];
            for (int v : st.reads)
                if (std::find(st.fromConditions.begin(), st.fromConditions.end(), v) ==
                    st.fromConditions.end())
                    check(state, v, index);
            state.vars.insert(st.writes.begin(), st.writes.end());
            return state;
        }
        const Block& c = r_.blocks[std::size_t(index)];
        if (c.kind == Block::Kind::Loop)
            return loop(index, state);
        if (c.kind == Block::Kind::Switch)
            return cases(index, state);
        // An if's side met here alone (its other side is the next item, walked by itself):
        // either may not run.
        return meet(walk(index, state), state);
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
                // The if's two sides (an if without else: the path around it); a side the
                // loop's first turn decides (`if (i == 0)`) alone.
                int other = -1;
                if (auto s = children_.find(block); s != children_.end())
                    for (int o : s->second)
                        if (o != index && r_.blocks[std::size_t(o)].selection == c.selection)
                            other = o;
                if (other >= 0)
                    done.insert(other);
                if (const std::optional<bool> runs = decided(index)) {
                    if (*runs)
                        state = walk(index, state);
                    else if (other >= 0)
                        state = walk(other, state);
                    continue;
                }
                const Assigned then = walk(index, state);
                const Assigned otherwise = other >= 0 ? walk(other, state) : state;
                state = meet(then, otherwise);
            } else if (c.kind == Block::Kind::Loop) {
                state = loop(index, state);
            } else {
                state = cases(index, state);
            }
        }
        if (b.jumps)
            state.unreachable = true;
        return state;
    }

    const StageReading& r_;
    const glsl::Function& f_;
    const std::string& source_;
    std::set<int> candidates_, reported_;
    std::map<int, double> known_; ///< loop variables' values on the turn walked
    std::map<int, std::vector<int>> children_;
    std::vector<std::pair<int, int>> found_;
};

} // namespace

void uninitialisedReads(const StageReading& r, const char* file, std::vector<Diagnosis>& out,
                        const std::string& source) {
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
        for (const auto& [v, s] : Walk(r, f, candidates, source).run()) {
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
