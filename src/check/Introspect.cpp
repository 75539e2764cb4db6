// The program's active variables, read in a job of runInChildren (a child process natively;
// in the page, on its WebGL2 context: PageJobs.cpp). Apart from Children.cpp so
// that the page, which has no processes, builds it too.

#include "CheckInternal.h"

#include <memory>
#include <sstream>

namespace llum::check {

Introspection introspect(const ProgramSource& source, double timeoutSeconds) {
    Introspection result;
    std::shared_ptr<StudentRenderer> renderer;
    ChildJob job;
    job.setup = [&]() -> std::string {
        try {
            renderer = std::make_shared<StudentRenderer>(source);
        } catch (const GlError& e) {
            return e.what();
        }
        return "";
    };
    job.describe = [&] {
        std::string text;
        for (bool a : {true, false})
            for (const ActiveVariable& v : a ? renderer->attributes() : renderer->uniforms())
                text += std::string(a ? "A " : "U ") + std::to_string(v.type) + " " +
                        std::to_string(v.size) + " " + v.name + "\n";
        return text;
    };
    const ChildOutcome o = runInChildren(job, timeoutSeconds);
    if (!o.setupError.empty()) {
        result.error = o.setupError;
        result.timedOut = o.setupTimedOut;
        return result;
    }
    std::istringstream in(o.description);
    std::string kind;
    ActiveVariable v;
    while (in >> kind >> v.type >> v.size) {
        in.get();
        std::getline(in, v.name);
        (kind == "A" ? result.attributes : result.uniforms).push_back(v);
    }
    return result;
}

} // namespace llum::check
