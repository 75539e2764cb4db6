#pragma once

// A student's shader stage read as data (llum_glsl: no OpenGL): its variables, functions and
// statements with their source positions, and what each statement reads and writes. The
// reading comes from glslang, a real GLSL front end; the driver stays the authority on
// compile errors, so a stage glslang cannot read is a reading with notes, never an error.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace llum::glsl {

enum class Stage { Vertex, Fragment };

/// Where a variable lives.
enum class Storage {
    In,        ///< an attribute (vertex stage) or a varying received (fragment stage)
    Out,       ///< a varying sent (vertex stage) or a colour output (fragment stage)
    Uniform,   ///< set by the application
    Global,    ///< a global of the stage (with or without an initialiser)
    Const,     ///< a `const`, folded to its value
    Local,     ///< declared in a function
    Parameter, ///< a function's parameter
    Builtin,   ///< gl_Position, gl_FragCoord, ...
};
const char* storageName(Storage s);

/// A GLSL type as far as the trace needs it.
struct Type {
    enum class Basic { Float, Int, Uint, Bool, Void, Other };
    Basic basic = Basic::Other;
    int rows = 1;      ///< components of a vector, rows of a matrix (1: a scalar)
    int columns = 1;   ///< columns of a matrix (1: not a matrix)
    int arraySize = 0; ///< 0: not an array
    std::string name;  ///< "vec3", "mat4", "float[3]", "Light" (a struct)

    bool traceable() const; ///< a scalar, vector or matrix of float/int/uint/bool (or an array)
    /// The vec4s one value takes in the trace: a column each for a matrix, an element each
    /// for an array.
    int chunks() const;
};

struct Variable {
    std::string name;
    Type type;
    Storage storage = Storage::Local;
    std::string function; ///< the function a local or parameter belongs to
    int line = 0;         ///< where it is declared (1-based; 0 when unknown)
    /// A value folded from the source (a const, a global or a local initialised with a
    /// constant and never assigned again): its components, column by column.
    std::vector<double> constant;
    bool written = false; ///< assigned somewhere in the stage (besides its initialiser)
};

enum class StatementKind {
    Declaration, ///< `vec3 L = ...;`
    Expression,  ///< `L = ...;`, `f(x, out y);`, `i++;`
    Return,      ///< `return e;` in a function that returns a value
};

/// A condition on the way to a statement: `variable OP value` holds (branch true) or does
/// not (branch false). Only the simple ones are recorded: a variable compared with a
/// constant (`mode == 0`, `k > 0.5`), a bool (`on`), its negation (`!on`).
struct Condition {
    int variable = -1;
    std::string op; ///< "==", "!=", "<", ">", "<=", ">="
    double value = 0.0;
    bool branch = true;
    /// Whether `x` for the variable takes this statement's side of the condition.
    bool holdsFor(double x) const;
};

/// A block of statements: a function's body, a branch of an if, a loop's or a switch's body.
/// What flows through the blocks (a variable given a value on every path, a loop that may not
/// run) is read from them.
struct Block {
    enum class Kind { Body, Then, Else, Loop, Switch };
    Kind kind = Kind::Body;
    std::string function;   ///< the function it is in
    int parent = -1;        ///< the enclosing block (-1: a function's body has none)
    int selection = -1;     ///< Then and Else: their if (the same number for both)
    bool jumps = false;     ///< a return, discard, break or continue directly in it
    int firstStatement = 0; ///< the first statement at or after its start (its place in order)
    std::vector<int> reads; ///< what its condition (an if's, a loop's test, a switch's) reads
    Condition test;         ///< Loop: its test when simple (`i < 3`), else variable -1
    bool testFirst = true;  ///< Loop: false for `do ... while` (its body runs at least once)
};

/// One statement of a function body, as the source spells it.
struct Statement {
    int id = 0;
    StatementKind kind = StatementKind::Expression;
    std::string function;     ///< the function it is in
    int line = 0, column = 0; ///< where it starts (1-based)
    std::size_t begin = 0;    ///< its byte range in the stage's text: [begin, end), ';' included
    std::size_t end = 0;
    std::vector<int> writes; ///< variables it assigns (indices into StageReading::variables)
    std::vector<int> reads;  ///< variables it reads
    /// The reads outside any call's arguments (the enclosing conditions' included): what
    /// flows into what it writes besides the calls' values.
    std::vector<int> direct;
    std::vector<std::string> calls;    ///< the stage's own functions it calls
    std::vector<std::string> builtins; ///< built-in functions and operators' names it uses
    std::string text;                  ///< its source on one line, spaces collapsed
    Type returned;                     ///< Return: the function's return type
    bool traceable = true;             ///< its value can be captured after it
    std::string why;                   ///< when not: why (a macro, a loop's header, a struct)
    bool braceable = true;             ///< may be wrapped in { } (not a declaration)
    std::vector<Condition> conditions; ///< the enclosing if's simple conditions
    int block = -1;                    ///< the innermost block it is in (StageReading::blocks)
    /// The reads only the enclosing conditions give it (in `reads` and `direct` too).
    std::vector<int> fromConditions;
};

/// A call of one of the stage's own functions, each call site its own.
struct CallSite {
    std::string function; ///< the callee's name
    int statement = -1;   ///< the statement it is in
    /// Argument k: the variables it reads, nested calls' values aside (those are the calls
    /// whose parent is this one and parentArgument k).
    std::vector<std::vector<int>> arguments;
    std::vector<int> outs;   ///< argument k's variable when the parameter is out/inout, else -1
    int parent = -1;         ///< the call (index into StageReading::calls) whose argument
    int parentArgument = -1; ///< this call's value is in; -1: the statement's own
};

struct Function {
    std::string name;      ///< "Difus"
    std::string signature; ///< glslang's mangled name, "Difus(vf3;vf3;vf3;"
    Type returned;
    int line = 0;
    std::vector<int> parameters; ///< indices into variables
    std::vector<int> statements; ///< indices into StageReading::statements, in source order
    std::size_t bodyBegin = 0;   ///< the byte just after its body's '{'
    std::size_t nameBegin = 0;   ///< the byte where its name starts
};

/// What llum reads of one stage.
struct StageReading {
    Stage stage = Stage::Fragment;
    bool read = false;              ///< glslang read it (otherwise only notes)
    std::vector<std::string> notes; ///< what could not be read, one line each
    std::vector<Variable> variables;
    std::vector<Function> functions;
    std::vector<Statement> statements;
    std::vector<Block> blocks; ///< in the order they start
    std::vector<CallSite> calls;
    std::size_t declarationsAt = 0; ///< where declarations may be added (after #version/#extension)

    const Function* function(std::string_view name) const;
    int variable(std::string_view name, Storage storage) const; ///< -1 when none
    /// The variables `variable`'s value depends on (itself included), following statements
    /// and calls, each call site its own: a call's value (or out parameter) depends on that
    /// call's arguments only, through what the callee's value depends on, so
    /// `d1 = Difus(N, L1, c1); d2 = Difus(N, L2, c2);` gives d1 c1 and not c2. Within a
    /// function it is flow-insensitive (every assignment of a variable counts), so a superset
    /// of what any one execution uses; a parameter of `variable`'s own function takes every
    /// call site's argument.
    std::vector<int> dependencies(int variable) const;
    /// The built-ins on the way to `variable` (the statements in dependencies' order).
    std::vector<std::string> builtinsTowards(int variable) const;
};

/// The limits of what is read: beyond them, a note and no reading (the driver still judges).
inline constexpr std::size_t MAX_READ_BYTES = 1u << 20;
inline constexpr int MAX_NESTING = 200;
inline constexpr std::size_t MAX_MACRO_EXPANSION = 1u << 20; ///< tokens

/// Reads one stage. `name` is for notes ("student.frag"). Never throws for any text.
StageReading readStage(Stage stage, std::string_view text, std::string_view name);

} // namespace llum::glsl
