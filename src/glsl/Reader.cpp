// A stage read by glslang (parsed only, uncalled functions kept), its tree turned into
// llum's Reading: variables by symbol, statements with their source ranges (glslang gives
// start points; the ends come from the tokens), and reads, writes and calls per statement.
#include "llum/glsl/Lexer.h"

#include "llum/glsl/Reading.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace llum::glsl {

using namespace glslang;

const char* storageName(Storage s) {
    switch (s) {
    case Storage::In:
        return "in";
    case Storage::Out:
        return "out";
    case Storage::Uniform:
        return "uniform";
    case Storage::Global:
        return "global";
    case Storage::Const:
        return "const";
    case Storage::Local:
        return "local";
    case Storage::Parameter:
        return "parameter";
    case Storage::Builtin:
        return "built-in";
    }
    return "?";
}

bool Type::traceable() const {
    return basic != Basic::Other && basic != Basic::Void && rows <= 4 && columns <= 4 &&
           arraySize <= 8;
}

int Type::chunks() const {
    return std::max(1, arraySize) * columns;
}

bool Condition::holdsFor(double x) const {
    bool r = false;
    if (op == "==")
        r = x == value;
    else if (op == "!=")
        r = x != value;
    else if (op == "<")
        r = x < value;
    else if (op == ">")
        r = x > value;
    else if (op == "<=")
        r = x <= value;
    else if (op == ">=")
        r = x >= value;
    return r == branch;
}

const Function* StageReading::function(std::string_view name) const {
    for (const Function& f : functions)
        if (f.name == name)
            return &f;
    return nullptr;
}

int StageReading::variable(std::string_view name, Storage storage) const {
    for (std::size_t i = 0; i < variables.size(); ++i)
        if (variables[i].name == name && variables[i].storage == storage)
            return int(i);
    return -1;
}

namespace {

std::once_flag initialised;

Type typeOf(const TType& t) {
    Type out;
    switch (t.getBasicType()) {
    case EbtFloat:
        out.basic = Type::Basic::Float;
        break;
    case EbtInt:
        out.basic = Type::Basic::Int;
        break;
    case EbtUint:
        out.basic = Type::Basic::Uint;
        break;
    case EbtBool:
        out.basic = Type::Basic::Bool;
        break;
    case EbtVoid:
        out.basic = Type::Basic::Void;
        break;
    default:
        out.basic = Type::Basic::Other;
    }
    std::string prefix = out.basic == Type::Basic::Int    ? "i"
                         : out.basic == Type::Basic::Uint ? "u"
                         : out.basic == Type::Basic::Bool ? "b"
                                                          : "";
    if (t.isMatrix()) {
        out.columns = t.getMatrixCols();
        out.rows = t.getMatrixRows();
        out.name = out.columns == out.rows
                       ? "mat" + std::to_string(out.columns)
                       : "mat" + std::to_string(out.columns) + "x" + std::to_string(out.rows);
        if (out.basic != Type::Basic::Float)
            out.basic = Type::Basic::Other;
    } else if (t.isVector()) {
        out.rows = t.getVectorSize();
        out.name = prefix + "vec" + std::to_string(out.rows);
    } else if (t.getBasicType() == EbtStruct || t.getBasicType() == EbtBlock) {
        out.basic = Type::Basic::Other;
        out.name = t.getTypeName().c_str();
    } else {
        out.name = out.basic == Type::Basic::Float  ? "float"
                   : out.basic == Type::Basic::Int  ? "int"
                   : out.basic == Type::Basic::Uint ? "uint"
                   : out.basic == Type::Basic::Bool ? "bool"
                   : out.basic == Type::Basic::Void ? "void"
                                                    : t.getBasicTypeString().c_str();
    }
    if (t.isArray()) {
        out.arraySize = t.isSizedArray() ? std::max(1, t.getOuterArraySize()) : 9;
        out.name += "[" + std::to_string(out.arraySize) + "]";
    }
    return out;
}

Storage storageOf(const TIntermSymbol& s) {
    const std::string name = s.getName().c_str();
    if (name.rfind("gl_", 0) == 0)
        return Storage::Builtin;
    switch (s.getQualifier().storage) {
    case EvqVaryingIn:
        return Storage::In;
    case EvqVaryingOut:
        return Storage::Out;
    case EvqUniform:
        return Storage::Uniform;
    case EvqGlobal:
        return Storage::Global;
    case EvqConst:
        return Storage::Const;
    case EvqIn:
    case EvqOut:
    case EvqInOut:
    case EvqConstReadOnly:
        return Storage::Parameter;
    case EvqTemporary:
        return Storage::Local;
    default:
        return Storage::Builtin;
    }
}

bool isAssignment(TOperator op) {
    return op >= EOpAssign && op <= EOpRightShiftAssign;
}
bool isIncrement(TOperator op) {
    return op == EOpPostIncrement || op == EOpPostDecrement || op == EOpPreIncrement ||
           op == EOpPreDecrement;
}

const char* builtinName(TOperator op) {
    switch (op) {
    case EOpNormalize:
        return "normalize";
    case EOpDot:
        return "dot";
    case EOpReflect:
        return "reflect";
    case EOpPow:
        return "pow";
    case EOpMax:
        return "max";
    case EOpMin:
        return "min";
    case EOpClamp:
        return "clamp";
    case EOpMix:
        return "mix";
    case EOpMatrixInverse:
        return "inverse";
    case EOpTranspose:
        return "transpose";
    case EOpLength:
        return "length";
    case EOpDistance:
        return "distance";
    case EOpCross:
        return "cross";
    case EOpAbs:
        return "abs";
    case EOpSqrt:
        return "sqrt";
    case EOpInverseSqrt:
        return "inversesqrt";
    case EOpFaceForward:
        return "faceforward";
    case EOpStep:
        return "step";
    case EOpSmoothStep:
        return "smoothstep";
    case EOpNegative:
        return "-";
    case EOpMatrixTimesVector:
        return "matrix*vector";
    case EOpMatrixTimesMatrix:
        return "matrix*matrix";
    case EOpVectorTimesMatrix:
        return "vector*matrix";
    case EOpConstructMat3x3:
        return "mat3()";
    case EOpConstructMat4x4:
        return "mat4()";
    default:
        return nullptr;
    }
}

// The symbol an l-value is made of (`a` of a.xyz, a[i].b), or null.
TIntermSymbol* baseSymbol(TIntermTyped* n) {
    for (int guard = 0; n && guard < 64; ++guard) {
        if (TIntermSymbol* s = n->getAsSymbolNode())
            return s;
        if (TIntermBinary* b = n->getAsBinaryNode())
            n = b->getLeft();
        else if (TIntermUnary* u = n->getAsUnaryNode())
            n = u->getOperand();
        else
            return nullptr;
    }
    return nullptr;
}

std::vector<double> constantOf(const TIntermConstantUnion& c) {
    std::vector<double> out;
    const TConstUnionArray& a = c.getConstArray();
    for (int i = 0; i < a.size(); ++i) {
        switch (a[i].getType()) {
        case EbtFloat:
        case EbtDouble:
            out.push_back(a[i].getDConst());
            break;
        case EbtInt:
            out.push_back(a[i].getIConst());
            break;
        case EbtUint:
            out.push_back(a[i].getUConst());
            break;
        case EbtBool:
            out.push_back(a[i].getBConst() ? 1 : 0);
            break;
        default:
            return {};
        }
    }
    return out;
}

struct Builder {
    StageReading& r;
    const Tokens& tokens;
    std::string_view text;
    std::map<long long, int> bySymbol;      // glslang's symbol id -> variable
    std::string function;                   // the function being read
    std::vector<std::vector<int>> controls; // the enclosing conditions' reads
    std::vector<Condition> conditionStack;  // one per control: variable -1 when not simple
    std::vector<int> blockStack;            // the blocks the statement being read is in
    int selections = 0;                     // ifs read so far (Block::selection)
    std::map<int, int> initialisers;        // variable -> times assigned (for constants)
    // Call sites: (callee signature, argument k's reads, argument k's base variable)
    struct Call {
        std::string callee;
        std::vector<std::vector<int>> arguments;
        std::vector<int> bases;
        std::vector<bool> outs;
        int statement;
        int parent = -1, parentArgument = -1;
    };
    std::vector<Call> calls;
    std::vector<std::pair<int, std::string>> returns; // statement -> function signature
    // Each function's parameters' qualifiers (a call's own list can be empty).
    std::map<std::string, std::vector<TStorageQualifier>> parameterQualifiers;

    int variableOf(TIntermSymbol& s) {
        const long long id = s.getId();
        if (auto it = bySymbol.find(id); it != bySymbol.end())
            return it->second;
        Variable v;
        v.name = s.getName().c_str();
        v.type = typeOf(s.getType());
        v.storage = storageOf(s);
        if (v.storage == Storage::Local || v.storage == Storage::Parameter)
            v.function = function;
        v.line = s.getLoc().line;
        if (s.getConstArray().size() > 0)
            v.constant = [&] {
                std::vector<double> out;
                const TConstUnionArray& a = s.getConstArray();
                for (int i = 0; i < a.size(); ++i)
                    out.push_back(a[i].getType() == EbtBool   ? (a[i].getBConst() ? 1 : 0)
                                  : a[i].getType() == EbtInt  ? a[i].getIConst()
                                  : a[i].getType() == EbtUint ? a[i].getUConst()
                                                              : a[i].getDConst());
                return out;
            }();
        r.variables.push_back(std::move(v));
        bySymbol[id] = int(r.variables.size()) - 1;
        return int(r.variables.size()) - 1;
    }

    // gl_Position and its kin: a member of the built-in block gl_PerVertex, a variable here.
    int blockMember(TIntermTyped* n) {
        TIntermBinary* b = n ? n->getAsBinaryNode() : nullptr;
        if (!b || b->getOp() != EOpIndexDirectStruct || !b->getLeft()->getAsSymbolNode() ||
            b->getLeft()->getType().getBasicType() != EbtBlock ||
            !b->getRight()->getAsConstantUnion())
            return -1;
        const TTypeList* members = b->getLeft()->getType().getStruct();
        const int index = b->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst();
        if (!members || index < 0 || index >= int(members->size()))
            return -1;
        const std::string name = (*members)[std::size_t(index)].type->getFieldName().c_str();
        for (std::size_t v = 0; v < r.variables.size(); ++v)
            if (r.variables[v].name == name && r.variables[v].storage == Storage::Builtin)
                return int(v);
        Variable v;
        v.name = name;
        v.type = typeOf(*(*members)[std::size_t(index)].type);
        v.storage = Storage::Builtin;
        v.line = b->getLoc().line;
        r.variables.push_back(std::move(v));
        return int(r.variables.size()) - 1;
    }

    // Reads, writes, calls and built-ins of an expression (iterative: no recursion on the
    // tree's depth).
    void expression(TIntermNode* root, Statement& st, int statementIndex) {
        struct Item {
            TIntermNode* node;
            bool written;   // an l-value being assigned
            int argumentOf; // index into calls, argument k's reads go there
            int argument;
        };
        std::vector<Item> stack{{root, false, -1, -1}};
        while (!stack.empty()) {
            const Item it = stack.back();
            stack.pop_back();
            TIntermNode* n = it.node;
            if (!n)
                continue;
            auto read = [&](int v) {
                st.reads.push_back(v);
                if (it.argumentOf < 0)
                    st.direct.push_back(v);
                if (it.argumentOf >= 0)
                    calls[std::size_t(it.argumentOf)].arguments[std::size_t(it.argument)].push_back(
                        v);
            };
            if (TIntermSymbol* s = n->getAsSymbolNode()) {
                const int v = variableOf(*s);
                if (it.written)
                    st.writes.push_back(v);
                else
                    read(v);
                continue;
            }
            if (n->getAsConstantUnion())
                continue;
            if (TIntermBinary* b = n->getAsBinaryNode()) {
                const TOperator op = b->getOp();
                if (const char* name = builtinName(op))
                    st.builtins.push_back(name);
                if (isAssignment(op)) {
                    // The l-value is written; its indices are read; a compound assignment
                    // or a partial one (a.x = ) reads it too.
                    TIntermSymbol* base = baseSymbol(b->getLeft());
                    if (const int member = blockMember(b->getLeft()); member >= 0) {
                        st.writes.push_back(member);
                        if (op != EOpAssign)
                            read(member);
                    } else if (base) {
                        const int v = variableOf(*base);
                        st.writes.push_back(v);
                        if (op != EOpAssign || b->getLeft() != base)
                            read(v);
                    }
                    pushIndices(b->getLeft(), stack, it);
                    stack.push_back({b->getRight(), false, it.argumentOf, it.argument});
                    continue;
                }
                stack.push_back({b->getRight(), false, it.argumentOf, it.argument});
                stack.push_back({b->getLeft(), it.written, it.argumentOf, it.argument});
                continue;
            }
            if (TIntermUnary* u = n->getAsUnaryNode()) {
                if (const char* name = builtinName(u->getOp()))
                    st.builtins.push_back(name);
                if (isIncrement(u->getOp())) {
                    if (TIntermSymbol* base = baseSymbol(u->getOperand())) {
                        const int v = variableOf(*base);
                        st.writes.push_back(v);
                        read(v);
                    }
                    continue;
                }
                stack.push_back({u->getOperand(), it.written, it.argumentOf, it.argument});
                continue;
            }
            if (TIntermSelection* s = n->getAsSelectionNode()) { // ?:
                stack.push_back({s->getFalseBlock(), false, it.argumentOf, it.argument});
                stack.push_back({s->getTrueBlock(), false, it.argumentOf, it.argument});
                stack.push_back({s->getCondition(), false, it.argumentOf, it.argument});
                continue;
            }
            if (TIntermAggregate* a = n->getAsAggregate()) {
                if (a->getOp() == EOpFunctionCall && a->isUserDefined()) {
                    const std::string callee = a->getName().c_str();
                    st.calls.push_back(callee.substr(0, callee.find('(')));
                    Call c{callee, {}, {}, {}, statementIndex, it.argumentOf, it.argument};
                    std::vector<TStorageQualifier> q(a->getQualifierList().begin(),
                                                     a->getQualifierList().end());
                    if (const auto pq = parameterQualifiers.find(callee);
                        q.empty() && pq != parameterQualifiers.end())
                        q = pq->second;
                    const TIntermSequence& args = a->getSequence();
                    c.arguments.resize(args.size());
                    c.bases.assign(args.size(), -1);
                    c.outs.assign(args.size(), false);
                    calls.push_back(std::move(c));
                    const int ci = int(calls.size()) - 1;
                    for (std::size_t k = args.size(); k-- > 0;) {
                        const bool out = k < q.size() && (q[k] == EvqOut || q[k] == EvqInOut);
                        calls[std::size_t(ci)].outs[k] = out;
                        TIntermTyped* arg = args[k]->getAsTyped();
                        if (out && arg)
                            if (TIntermSymbol* base = baseSymbol(arg)) {
                                const int v = variableOf(*base);
                                st.writes.push_back(v);
                                calls[std::size_t(ci)].bases[k] = v;
                                if (k < q.size() && q[k] == EvqInOut)
                                    stack.push_back({args[k], false, ci, int(k)});
                                continue;
                            }
                        stack.push_back({args[k], false, ci, int(k)});
                    }
                    continue;
                }
                if (const char* name = builtinName(a->getOp()))
                    st.builtins.push_back(name);
                const TIntermSequence& seq = a->getSequence();
                for (auto c = seq.rbegin(); c != seq.rend(); ++c)
                    stack.push_back({*c, false, it.argumentOf, it.argument});
                continue;
            }
        }
        dedupe(st.reads);
        dedupe(st.writes);
        dedupe(st.direct);
    }

    template <class Stack, class It>
    static void pushIndices(TIntermTyped* lvalue, Stack& stack, const It& it) {
        for (int guard = 0; lvalue && guard < 64; ++guard) {
            TIntermBinary* b = lvalue->getAsBinaryNode();
            if (!b)
                return;
            if (b->getOp() == EOpIndexIndirect)
                stack.push_back({b->getRight(), false, it.argumentOf, it.argument});
            lvalue = b->getLeft();
        }
    }

    static void dedupe(std::vector<int>& v) {
        std::vector<int> seen;
        for (int x : v)
            if (std::find(seen.begin(), seen.end(), x) == seen.end())
                seen.push_back(x);
        v = std::move(seen);
    }

    // The leftmost source position in a subtree (glslang gives an assignment the '=').
    static TSourceLoc leftmost(TIntermNode* root) {
        TSourceLoc best = root->getLoc();
        std::vector<TIntermNode*> stack{root};
        std::size_t visited = 0;
        while (!stack.empty() && visited++ < 100000) {
            TIntermNode* n = stack.back();
            stack.pop_back();
            if (!n)
                continue;
            const TSourceLoc l = n->getLoc();
            if (l.line > 0 &&
                (l.line < best.line || (l.line == best.line && l.column < best.column)))
                best = l;
            if (TIntermBinary* b = n->getAsBinaryNode()) {
                stack.push_back(b->getLeft());
                stack.push_back(b->getRight());
            } else if (TIntermUnary* u = n->getAsUnaryNode()) {
                stack.push_back(u->getOperand());
            } else if (TIntermAggregate* a = n->getAsAggregate()) {
                for (TIntermNode* c : a->getSequence())
                    stack.push_back(c);
            } else if (TIntermSelection* s = n->getAsSelectionNode()) {
                stack.push_back(s->getCondition());
                stack.push_back(s->getTrueBlock());
                stack.push_back(s->getFalseBlock());
            }
        }
        return best;
    }

    // [begin, end) of the statement around token `at`: back to a ; { } ) else do : at depth 0,
    // forward to the ; at depth 0. Returns false when the tokens do not make a statement.
    bool bounds(std::size_t at, std::size_t& first, std::size_t& last) const {
        const auto& t = tokens.all();
        if (at >= t.size())
            return false;
        std::size_t i = at;
        int depth = 0;
        while (i > 0) {
            const std::string_view s = tokens.text(t[i - 1]);
            if (t[i - 1].kind == Token::Kind::Directive)
                break;
            if (depth == 0 && (s == ";" || s == "{" || s == "}" || s == ")" || s == "else" ||
                               s == "do" || s == ":"))
                break;
            if (s == "(" && i >= 2 && tokens.is(i - 2, "for"))
                break; // for (int i = 0; ...)
            if (s == "]")
                ++depth;
            else if (s == "[")
                --depth;
            if (depth < 0)
                return false;
            --i;
        }
        first = i;
        depth = 0;
        for (std::size_t k = first; k < t.size(); ++k) {
            const std::string_view s = tokens.text(t[k]);
            if (t[k].kind == Token::Kind::Directive)
                return false;
            if (s == "(" || s == "[" || s == "{")
                ++depth;
            else if (s == ")" || s == "]" || s == "}")
                --depth;
            if (depth < 0)
                return false;
            if (depth == 0 && s == ";") {
                last = k;
                return true;
            }
        }
        return false;
    }

    std::string oneLine(std::size_t begin, std::size_t end) const {
        std::string out;
        bool space = false;
        for (std::size_t i = begin; i < end && i < text.size(); ++i) {
            const char c = text[i];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                space = !out.empty();
                continue;
            }
            if (space)
                out += ' ';
            space = false;
            out += c;
        }
        return out;
    }

    void addStatement(TIntermNode* node, StatementKind kind, Function& f, const Type& returned) {
        Statement st;
        st.id = int(r.statements.size());
        st.kind = kind;
        st.function = f.name;
        st.returned = returned;
        const int index = st.id;
        expression(kind == StatementKind::Return ? node->getAsBranchNode()->getExpression() : node,
                   st, index);
        for (const auto& c : controls)
            for (int v : c) {
                if (std::find(st.reads.begin(), st.reads.end(), v) == st.reads.end()) {
                    st.reads.push_back(v);
                    st.fromConditions.push_back(v);
                }
                if (std::find(st.direct.begin(), st.direct.end(), v) == st.direct.end())
                    st.direct.push_back(v);
            }
        for (const Condition& c : conditionStack)
            if (c.variable >= 0)
                st.conditions.push_back(c);
        st.block = blockStack.empty() ? -1 : blockStack.back();
        const TSourceLoc loc = kind == StatementKind::Return ? node->getLoc() : leftmost(node);
        st.line = loc.line;
        st.column = loc.column;
        std::size_t first = 0, last = 0;
        if (!bounds(tokens.at(loc.line, loc.column), first, last)) {
            st.traceable = false;
            st.why = "its source could not be delimited (a macro?)";
            st.begin = st.end = tokens.offset(loc.line, loc.column);
        } else {
            const auto& t = tokens.all();
            st.begin = t[first].begin;
            st.end = t[last].end;
            st.line = t[first].line;
            st.column = t[first].column;
            st.text = oneLine(st.begin, st.end);
            // Each written variable's name must be in the statement's own text, or the
            // statement came from a macro and its place is not the text's.
            for (int w : st.writes) {
                const std::string& name = r.variables[std::size_t(w)].name;
                bool found = false;
                for (std::size_t k = first; k <= last && !found; ++k)
                    found = tokens.text(t[k]) == name;
                if (!found && kind != StatementKind::Return) {
                    st.traceable = false;
                    st.why = "written through a macro: " + name;
                }
            }
            if (kind == StatementKind::Declaration) {
                st.braceable = false;
                if (first > 0 && (tokens.is(first - 1, ")") || tokens.is(first - 1, "else"))) {
                    // for (int i = 0; ...) or a declaration as a branch's only statement.
                    st.traceable = false;
                    st.why = "a declaration in a loop's header or as a branch's only statement";
                }
            }
            if (first > 1 && tokens.is(first - 1, "(") && tokens.is(first - 2, "for")) {
                st.traceable = false;
                st.braceable = false;
                st.why = "a loop's header";
            }
        }
        for (int w : st.writes)
            if (!r.variables[std::size_t(w)].type.traceable()) {
                st.traceable = false;
                st.why = r.variables[std::size_t(w)].name + " is a " +
                         r.variables[std::size_t(w)].type.name + ": not traced";
            }
        if (kind == StatementKind::Return && !returned.traceable()) {
            st.traceable = false;
            st.why = "returns a " + returned.name + ": not traced";
        }
        if (kind == StatementKind::Declaration)
            if (TIntermConstantUnion* c = node->getAsBinaryNode()->getRight()->getAsConstantUnion())
                for (int w : st.writes)
                    r.variables[std::size_t(w)].constant = constantOf(*c);
        if (kind == StatementKind::Return)
            returns.push_back({index, f.signature});
        f.statements.push_back(index);
        r.statements.push_back(std::move(st));
    }

    // `mode == 0`, `k > 0.5`, `on`, `!on`: a variable against a constant (else variable -1).
    Condition simpleCondition(TIntermTyped* c) {
        Condition out;
        if (!c)
            return out;
        if (TIntermSymbol* s = c->getAsSymbolNode(); s && s->getBasicType() == EbtBool) {
            out.variable = variableOf(*s);
            out.op = "==";
            out.value = 1.0;
            return out;
        }
        if (TIntermUnary* u = c->getAsUnaryNode(); u && u->getOp() == EOpLogicalNot)
            if (TIntermSymbol* s = u->getOperand()->getAsSymbolNode()) {
                out.variable = variableOf(*s);
                out.op = "==";
                out.value = 0.0;
                return out;
            }
        TIntermBinary* b = c->getAsBinaryNode();
        if (!b)
            return out;
        static const std::map<TOperator, std::pair<const char*, const char*>> ops = {
            {EOpEqual, {"==", "=="}},         {EOpNotEqual, {"!=", "!="}},
            {EOpLessThan, {"<", ">"}},        {EOpGreaterThan, {">", "<"}},
            {EOpLessThanEqual, {"<=", ">="}}, {EOpGreaterThanEqual, {">=", "<="}}};
        const auto op = ops.find(b->getOp());
        if (op == ops.end())
            return out;
        TIntermSymbol* left = b->getLeft()->getAsSymbolNode();
        TIntermSymbol* right = b->getRight()->getAsSymbolNode();
        TIntermConstantUnion* lc = b->getLeft()->getAsConstantUnion();
        TIntermConstantUnion* rc = b->getRight()->getAsConstantUnion();
        // A conversion of the variable (`mode == 0.0` on an int) is the variable too.
        if (!left)
            if (TIntermUnary* u = b->getLeft()->getAsUnaryNode())
                left = u->getOperand()->getAsSymbolNode();
        if (!right)
            if (TIntermUnary* u = b->getRight()->getAsUnaryNode())
                right = u->getOperand()->getAsSymbolNode();
        if (left && rc) {
            const std::vector<double> v = constantOf(*rc);
            if (v.size() != 1)
                return out;
            out.variable = variableOf(*left);
            out.op = op->second.first;
            out.value = v[0];
        } else if (right && lc) {
            const std::vector<double> v = constantOf(*lc);
            if (v.size() != 1)
                return out;
            out.variable = variableOf(*right);
            out.op = op->second.second; // 0 == mode: mode == 0
            out.value = v[0];
        }
        return out;
    }

    // A declaration's initialiser: `vec3 L = ...` is an EOpAssign whose symbol sits where
    // the node is (an assignment's node sits at its '=').
    static bool isDeclaration(TIntermBinary* b) {
        if (b->getOp() != EOpAssign)
            return false;
        TIntermSymbol* s = b->getLeft()->getAsSymbolNode();
        return s && s->getLoc().line == b->getLoc().line &&
               s->getLoc().column == b->getLoc().column;
    }

    void statements(TIntermNode* root, Function& f, const Type& returned) {
        // Iterative over the statement tree; conditions push their reads as control.
        struct Item {
            TIntermNode* node;
            int popControl;  // > 0: after this item, pop that many controls
            int branch = -1; // 0 or 1: this block is the innermost condition's false/true side
            int block = -1;  // >= 0: entering that block (-2: leaving the innermost one)
        };
        auto open = [&](Block b) {
            b.function = f.name;
            b.parent = blockStack.empty() ? -1 : blockStack.back();
            b.firstStatement = int(r.statements.size());
            r.blocks.push_back(std::move(b));
            return int(r.blocks.size()) - 1;
        };
        blockStack.push_back(open(Block{}));
        std::vector<Item> stack{{root, 0}};
        while (!stack.empty()) {
            const Item it = stack.back();
            stack.pop_back();
            if (it.block == -2) {
                blockStack.pop_back();
                continue;
            }
            if (it.block >= 0) {
                // Entering a branch or a body: its place is where its statements start.
                r.blocks[std::size_t(it.block)].firstStatement = int(r.statements.size());
                blockStack.push_back(it.block);
            }
            if (it.popControl > 0) {
                for (int k = 0; k < it.popControl && !controls.empty(); ++k) {
                    controls.pop_back();
                    conditionStack.pop_back();
                }
                continue;
            }
            if (it.branch >= 0 && !conditionStack.empty())
                conditionStack.back().branch = it.branch == 1;
            TIntermNode* n = it.node;
            if (!n)
                continue;
            if (TIntermAggregate* a = n->getAsAggregate(); a && a->getOp() == EOpSequence) {
                const TIntermSequence& seq = a->getSequence();
                for (auto c = seq.rbegin(); c != seq.rend(); ++c)
                    stack.push_back({*c, 0});
                continue;
            }
            if (TIntermSelection* s = n->getAsSelectionNode(); s && s->getBasicType() == EbtVoid) {
                Statement cond;
                expression(s->getCondition(), cond, -1);
                Block then;
                then.kind = Block::Kind::Then;
                then.reads = cond.reads;
                then.selection = selections++;
                Block otherwise = then;
                otherwise.kind = Block::Kind::Else;
                const int t = open(then);
                const int e = s->getFalseBlock() ? open(otherwise) : -1;
                stack.push_back({nullptr, 1});
                if (e >= 0) {
                    stack.push_back({nullptr, 0, -1, -2});
                    stack.push_back({s->getFalseBlock(), 0, 0, e});
                }
                stack.push_back({nullptr, 0, -1, -2});
                stack.push_back({s->getTrueBlock(), 0, 1, t});
                controls.push_back(cond.reads);
                conditionStack.push_back(simpleCondition(s->getCondition()));
                continue;
            }
            if (TIntermLoop* l = n->getAsLoopNode()) {
                Statement cond;
                expression(l->getTest(), cond, -1);
                expression(l->getTerminal(), cond, -1);
                Block loop;
                loop.kind = Block::Kind::Loop;
                loop.testFirst = l->testFirst();
                loop.reads = cond.reads;
                if (l->getTest())
                    loop.test = simpleCondition(l->getTest());
                const int b = open(loop);
                stack.push_back({nullptr, 1});
                stack.push_back({nullptr, 0, -1, -2});
                stack.push_back({l->getBody(), 0, -1, b});
                controls.push_back(cond.reads);
                conditionStack.push_back({});
                continue;
            }
            if (TIntermSwitch* s = n->getAsSwitchNode()) {
                Statement cond;
                expression(s->getCondition(), cond, -1);
                Block sw;
                sw.kind = Block::Kind::Switch;
                sw.reads = cond.reads;
                const int b = open(sw);
                stack.push_back({nullptr, 1});
                stack.push_back({nullptr, 0, -1, -2});
                stack.push_back({s->getBody(), 0, -1, b});
                controls.push_back(cond.reads);
                conditionStack.push_back({});
                continue;
            }
            if (TIntermBranch* b = n->getAsBranchNode()) {
                const TOperator op = b->getFlowOp();
                if (!blockStack.empty() &&
                    (op == EOpReturn || op == EOpKill || op == EOpBreak || op == EOpContinue))
                    r.blocks[std::size_t(blockStack.back())].jumps = true;
                if (b->getFlowOp() == EOpReturn && b->getExpression())
                    addStatement(n, StatementKind::Return, f, returned);
                continue; // break, continue, discard, case labels
            }
            if (TIntermBinary* b = n->getAsBinaryNode(); b && isDeclaration(b)) {
                addStatement(n, StatementKind::Declaration, f, returned);
                continue;
            }
            if (n->getAsTyped())
                addStatement(n, StatementKind::Expression, f, returned);
        }
        blockStack.pop_back();
    }

    void merge() {
        // Declarators of one declaration (`float a = 1.0, b = 2.0;`) end at the same ';':
        // one statement writing both.
        std::vector<Statement> merged;
        std::vector<int> renumber(r.statements.size());
        for (Statement& st : r.statements) {
            if (!merged.empty() && st.traceable && merged.back().traceable &&
                merged.back().end == st.end && merged.back().begin <= st.begin &&
                merged.back().kind == st.kind && st.kind == StatementKind::Declaration) {
                Statement& m = merged.back();
                m.writes.insert(m.writes.end(), st.writes.begin(), st.writes.end());
                m.reads.insert(m.reads.end(), st.reads.begin(), st.reads.end());
                m.direct.insert(m.direct.end(), st.direct.begin(), st.direct.end());
                m.calls.insert(m.calls.end(), st.calls.begin(), st.calls.end());
                m.builtins.insert(m.builtins.end(), st.builtins.begin(), st.builtins.end());
                renumber[std::size_t(st.id)] = m.id;
                continue;
            }
            renumber[std::size_t(st.id)] = int(merged.size());
            st.id = int(merged.size());
            merged.push_back(std::move(st));
        }
        for (Block& b : r.blocks)
            b.firstStatement = std::size_t(b.firstStatement) < renumber.size()
                                   ? renumber[std::size_t(b.firstStatement)]
                                   : int(merged.size());
        r.statements = std::move(merged);
        for (Function& f : r.functions) {
            std::vector<int> s;
            for (int i : f.statements)
                if (s.empty() || s.back() != renumber[std::size_t(i)])
                    s.push_back(renumber[std::size_t(i)]);
            f.statements = std::move(s);
        }
        for (Call& c : calls)
            c.statement = c.statement < 0 ? -1 : renumber[std::size_t(c.statement)];
        for (auto& [s, sig] : returns)
            s = renumber[std::size_t(s)];
        for (const Call& c : calls) {
            CallSite site;
            site.function = c.callee.substr(0, c.callee.find('('));
            site.statement = c.statement;
            site.arguments = c.arguments;
            for (std::vector<int>& a : site.arguments)
                dedupe(a);
            site.outs.assign(c.bases.size(), -1);
            for (std::size_t k = 0; k < c.bases.size(); ++k)
                if (c.outs[k])
                    site.outs[k] = c.bases[k];
            site.parent = c.parent;
            site.parentArgument = c.parentArgument;
            r.calls.push_back(std::move(site));
        }
    }
};

} // namespace

// The data flow, each call site its own. A function's value (or an out parameter's) is
// summarised once: the variables on the way inside it and the parameters it reaches; a call
// maps those parameters to its own arguments.
namespace {

class Flow {
  public:
    explicit Flow(const StageReading& r) : r_(r), writers_(r.variables.size()) {
        for (const Statement& st : r.statements)
            for (int w : st.writes)
                writers_[std::size_t(w)].push_back(st.id);
        callsIn_.resize(r.statements.size());
        nested_.resize(r.calls.size());
        for (std::size_t c = 0; c < r.calls.size(); ++c) {
            const CallSite& site = r.calls[c];
            if (site.statement >= 0 && std::size_t(site.statement) < callsIn_.size())
                callsIn_[std::size_t(site.statement)].push_back(int(c));
            if (site.parent >= 0 && std::size_t(site.parent) < r.calls.size())
                nested_[std::size_t(site.parent)].push_back(int(c));
            callsOf_[site.function].push_back(int(c));
        }
    }

    std::vector<int> dependencies(int variable) {
        Walk w;
        w.function = r_.variables[std::size_t(variable)].function;
        w.free = true;
        visit(w, variable);
        run(w);
        return {w.visited.begin(), w.visited.end()};
    }

  private:
    // One closure: variables to visit, those visited, the parameters of `function` reached.
    struct Walk {
        std::string function; ///< whose parameters are recorded (summary) or followed (free)
        bool free = false;    ///< a parameter of `function` takes every call site's argument
        std::vector<int> stack;
        std::set<int> visited;
        std::set<int> parameters; ///< positions
    };
    struct Summary {
        std::set<int> visited, parameters;
        bool done = false;
    };

    int position(const Function& f, int variable) const {
        for (std::size_t k = 0; k < f.parameters.size(); ++k)
            if (f.parameters[k] == variable)
                return int(k);
        return -1;
    }

    void visit(Walk& w, int v) {
        if (v >= 0 && std::size_t(v) < r_.variables.size() && w.visited.insert(v).second)
            w.stack.push_back(v);
    }

    // What argument k of call c brings: its reads and its nested calls' values.
    void argument(Walk& w, int c, int k) {
        const CallSite& site = r_.calls[std::size_t(c)];
        if (std::size_t(k) < site.arguments.size())
            for (int v : site.arguments[std::size_t(k)])
                visit(w, v);
        for (int n : nested_[std::size_t(c)])
            if (r_.calls[std::size_t(n)].parentArgument == k)
                value(w, n, -1);
    }

    // Call c's value (target -1) or its out argument `target`, into the walk.
    void value(Walk& w, int c, int target) {
        const CallSite& site = r_.calls[std::size_t(c)];
        const Summary& s = summary(site.function, target);
        for (int v : s.visited)
            w.visited.insert(v); // inside the callee: already followed there
        for (int k : s.parameters)
            argument(w, c, k);
    }

    const Summary& summary(const std::string& function, int target) {
        Summary& s = summaries_[{function, target}];
        if (s.done)
            return s;
        s.done = true; // a call back into itself (recursion) adds nothing
        const Function* f = r_.function(function);
        Walk w;
        w.function = function;
        if (f) {
            if (target < 0) {
                for (int si : f->statements) {
                    const Statement& st = r_.statements[std::size_t(si)];
                    if (st.kind == StatementKind::Return)
                        fromStatement(w, st, -1);
                }
            } else if (std::size_t(target) < f->parameters.size()) {
                visit(w, f->parameters[std::size_t(target)]);
            }
        }
        run(w);
        Summary& out = summaries_[{function, target}];
        out.visited = std::move(w.visited);
        out.parameters = std::move(w.parameters);
        out.done = true;
        return out;
    }

    // What statement st puts into `v` (-1: its returned value).
    void fromStatement(Walk& w, const Statement& st, int v) {
        bool viaOut = false;
        for (int c : callsIn_[std::size_t(st.id)]) {
            const CallSite& site = r_.calls[std::size_t(c)];
            for (std::size_t k = 0; k < site.outs.size(); ++k)
                if (v >= 0 && site.outs[k] == v) {
                    value(w, c, int(k));
                    viaOut = true;
                }
        }
        if (viaOut)
            return;
        for (int d : st.direct)
            visit(w, d);
        for (int c : callsIn_[std::size_t(st.id)])
            if (r_.calls[std::size_t(c)].parent < 0)
                value(w, c, -1);
    }

    void run(Walk& w) {
        while (!w.stack.empty()) {
            const int v = w.stack.back();
            w.stack.pop_back();
            const Variable& var = r_.variables[std::size_t(v)];
            if (var.storage == Storage::Parameter) {
                const Function* f = r_.function(var.function);
                const int k = f ? position(*f, v) : -1;
                if (k >= 0) {
                    if (var.function == w.function && !w.free) {
                        w.parameters.insert(k); // the call site says what comes in
                    } else {
                        for (int c : callsOf_[var.function])
                            argument(w, c, k);
                    }
                }
            }
            for (int si : writers_[std::size_t(v)])
                fromStatement(w, r_.statements[std::size_t(si)], v);
        }
    }

    const StageReading& r_;
    std::vector<std::vector<int>> writers_;
    std::vector<std::vector<int>> callsIn_;           ///< per statement, the calls in it
    std::vector<std::vector<int>> nested_;            ///< per call, the calls in its arguments
    std::map<std::string, std::vector<int>> callsOf_; ///< per function, the calls of it
    std::map<std::pair<std::string, int>, Summary> summaries_;
};

} // namespace

std::vector<int> StageReading::dependencies(int variable) const {
    if (variable < 0 || std::size_t(variable) >= variables.size())
        return {};
    return Flow(*this).dependencies(variable);
}

std::vector<std::string> StageReading::builtinsTowards(int variable) const {
    const std::vector<int> deps = dependencies(variable);
    std::set<std::string> names;
    for (const Statement& st : statements) {
        bool relevant = false;
        for (int w : st.writes)
            relevant = relevant || std::binary_search(deps.begin(), deps.end(), w);
        if (st.kind == StatementKind::Return)
            relevant = true; // a function's value may reach it: over-approximate
        if (relevant)
            names.insert(st.builtins.begin(), st.builtins.end());
    }
    return {names.begin(), names.end()};
}

StageReading readStage(Stage stage, std::string_view text, std::string_view name) {
    StageReading r;
    r.stage = stage;
    const std::string where(name);
    if (text.size() > MAX_READ_BYTES) {
        r.notes.push_back(where + ": " + std::to_string(text.size()) +
                          " bytes: too big to read (at most " + std::to_string(MAX_READ_BYTES) +
                          "); only the driver judges it");
        return r;
    }
    const std::string clean = withoutLineDirectives(text);
    const Tokens tokens(clean);
    if (tokens.maxNesting() > MAX_NESTING) {
        r.notes.push_back(where + ": brackets nested " + std::to_string(tokens.maxNesting()) +
                          " deep: too deep to read (at most " + std::to_string(MAX_NESTING) + ")");
        return r;
    }
    // glslang's tree is walked recursively by glslang itself: a statement of thousands of
    // tokens (a + a + a ...) is as deep.
    {
        std::size_t run = 0, longest = 0;
        for (const Token& t : tokens.all()) {
            const std::string_view s = tokens.text(t);
            run = (s == ";" || s == "{" || s == "}") ? 0 : run + 1;
            longest = std::max(longest, run);
        }
        if (longest > 4000) {
            r.notes.push_back(where + ": a statement of " + std::to_string(longest) +
                              " tokens: too long to read (at most 4000)");
            return r;
        }
    }
    if (macroExpansionBound(tokens, MAX_MACRO_EXPANSION) >= MAX_MACRO_EXPANSION) {
        r.notes.push_back(where + ": its macros expand to over " +
                          std::to_string(MAX_MACRO_EXPANSION) + " tokens: not read");
        return r;
    }
    for (const Token& t : tokens.all()) {
        const std::string_view d = tokens.text(t);
        if (t.kind == Token::Kind::Directive && d.find("include") != std::string_view::npos &&
            d.find("#include") == 0) {
            r.notes.push_back(where + ":" + std::to_string(t.line) + ": #include: not read");
            return r;
        }
    }
    for (const Token& t : tokens.all()) {
        if (t.kind != Token::Kind::Directive)
            break;
        r.declarationsAt = t.end; // after the leading #version and #extension lines
    }

    std::call_once(initialised, [] { InitializeProcess(); });
    const EShLanguage language = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
    TShader shader(language);
    const char* strings[] = {clean.c_str()};
    const int lengths[] = {int(clean.size())};
    const char* names[] = {where.c_str()};
    shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
    shader.setEnvInput(EShSourceGlsl, language, EShClientNone, 0);
    shader.setEnvClient(EShClientNone, EShTargetClientVersion(0));
    shader.setEnvTarget(EShTargetNone, EShTargetLanguageVersion(0));
    const auto messages = EShMessages(EShMsgKeepUncalled | EShMsgRelaxedErrors);
    if (!shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, messages)) {
        std::istringstream log(shader.getInfoLog());
        std::string line;
        while (std::getline(log, line))
            if (line.rfind("ERROR:", 0) == 0) {
                r.notes.push_back(where + ": glslang cannot read it: " + line.substr(7));
                break;
            }
        if (r.notes.empty())
            r.notes.push_back(where + ": glslang cannot read it");
        return r;
    }
    TIntermediate* tree = shader.getIntermediate();
    TIntermAggregate* root =
        tree && tree->getTreeRoot() ? tree->getTreeRoot()->getAsAggregate() : nullptr;
    if (!root) {
        r.notes.push_back(where + ": glslang read nothing");
        return r;
    }
    Builder b{r, tokens, clean, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
    for (TIntermNode* n : root->getSequence())
        if (TIntermAggregate* a = n->getAsAggregate(); a && a->getOp() == EOpFunction) {
            std::vector<TStorageQualifier>& q = b.parameterQualifiers[a->getName().c_str()];
            if (!a->getSequence().empty())
                if (TIntermAggregate* params = a->getSequence()[0]->getAsAggregate())
                    for (TIntermNode* p : params->getSequence())
                        if (TIntermTyped* t = p->getAsTyped())
                            q.push_back(t->getQualifier().storage);
        }
    for (TIntermNode* n : root->getSequence()) {
        TIntermAggregate* a = n->getAsAggregate();
        if (a && a->getOp() == EOpFunction) {
            Function f;
            const std::string signature = a->getName().c_str();
            f.signature = signature;
            f.name = signature.substr(0, signature.find('('));
            f.returned = typeOf(a->getType());
            f.line = a->getLoc().line;
            b.function = f.name;
            const TIntermSequence& seq = a->getSequence();
            if (!seq.empty())
                if (TIntermAggregate* params = seq[0]->getAsAggregate())
                    for (TIntermNode* p : params->getSequence())
                        if (TIntermSymbol* s = p->getAsSymbolNode())
                            f.parameters.push_back(b.variableOf(*s));
            // Its name and body in the text: the name's token before '(' at this line.
            for (std::size_t k = tokens.at(f.line, 1); k + 1 < tokens.all().size(); ++k) {
                if (tokens.text(tokens.all()[k]) == f.name && tokens.is(k + 1, "(")) {
                    f.nameBegin = tokens.all()[k].begin;
                    for (std::size_t m = k + 1; m < tokens.all().size(); ++m)
                        if (tokens.is(m, "{")) {
                            f.bodyBegin = tokens.all()[m].end;
                            break;
                        } else if (tokens.is(m, ";")) {
                            break; // a prototype
                        }
                    break;
                }
            }
            r.functions.push_back(std::move(f));
            Function& placed = r.functions.back();
            for (std::size_t k = 1; k < seq.size(); ++k)
                b.statements(seq[k], placed, placed.returned);
            continue;
        }
        if (a && a->getOp() == EOpLinkerObjects) {
            for (TIntermNode* o : a->getSequence())
                if (TIntermSymbol* s = o->getAsSymbolNode())
                    b.variableOf(*s);
            continue;
        }
        // A global's initialiser: `vec3 posFocus = vec3(1, 1, 1);` (a sequence of them).
        std::vector<TIntermNode*> inits{n};
        if (a && a->getOp() == EOpSequence)
            inits.assign(a->getSequence().begin(), a->getSequence().end());
        for (TIntermNode* init : inits)
            if (TIntermBinary* bin = init ? init->getAsBinaryNode() : nullptr;
                bin && bin->getOp() == EOpAssign)
                if (TIntermSymbol* s = bin->getLeft()->getAsSymbolNode()) {
                    const int v = b.variableOf(*s);
                    if (TIntermConstantUnion* c = bin->getRight()->getAsConstantUnion())
                        r.variables[std::size_t(v)].constant = constantOf(*c);
                }
    }
    b.merge();
    // A global's line is its declaration's: the first time its name is at brace depth 0.
    {
        std::map<std::string, int> declared;
        int depth = 0;
        for (const Token& t : tokens.all()) {
            const std::string_view s = tokens.text(t);
            if (s == "{")
                ++depth;
            else if (s == "}")
                --depth;
            else if (depth == 0 && t.kind == Token::Kind::Identifier)
                declared.emplace(std::string(s), t.line);
        }
        for (Variable& v : r.variables)
            if (v.storage == Storage::In || v.storage == Storage::Out ||
                v.storage == Storage::Uniform || v.storage == Storage::Global ||
                v.storage == Storage::Const)
                if (const auto it = declared.find(v.name); it != declared.end())
                    v.line = it->second;
    }
    // Locals and globals initialised with a constant and never assigned again are constants.
    std::map<int, int> assignments;
    for (const Statement& st : r.statements)
        for (int w : st.writes)
            ++assignments[w];
    for (std::size_t v = 0; v < r.variables.size(); ++v) {
        Variable& var = r.variables[v];
        const int times = assignments[int(v)];
        var.written = var.storage == Storage::Local ? times > 1 : times > 0;
        if (var.written && var.storage != Storage::Const)
            var.constant.clear();
    }
    r.read = true;
    return r;
}

} // namespace llum::glsl
