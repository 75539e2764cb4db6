// The student's program drawing the viewer's frames in a child process: `llum-student --serve`
// on one end of two pipes, StudentServer on the other. The protocol (docs/viewer.md):
//
//   child -> caller, once, after the program built:  u32 READY
//   caller -> child, a request per frame:            u32 REQUEST, u32 meshes follow (0 or 1),
//     i32 width, height, f32 background[3], the camera (f32 eye[3] target[3] up[3],
//     u32 projection, f32 fovy height near far), f32 ambient[3], u32 lights, per light
//     (u32 directional, u32 space, f32 position[3] direction[3] color[3] attenuation[3]),
//     u32 objects, per object f32 transform[16]; with meshes, per object seven arrays, each a
//     u64 count and its elements: positions, normals, ambient, diffuse, specular (vec3),
//     shininess (f32), indices (u32)
//   child -> caller, its answer:                     u32 IMAGE, i32 width, height, RGBA8 rows
//
// Both ends are this binary on this machine: the numbers go in its own byte order.
#include "llum/check/StudentServer.h"

#include "llum/io/CpuTime.h"

#include "CheckInternal.h"
#include "StudentHelper.h"
#include "llum/gl/Context.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t READY = 0x4b4f4c4c, REQUEST = 0x51524c4c, IMAGE = 0x4d494c4c;
// What a request may ask for: a malformed one ends the child instead of allocating wildly.
constexpr int MAX_SIZE = 16384;
constexpr std::uint64_t MAX_ELEMENTS = std::uint64_t(1) << 28;
constexpr std::uint32_t MAX_OBJECTS = 1u << 20;
// A frame of 1280x720 is 3.7 MB: a larger pipe than the 64 KiB default means fewer switches
// between the two processes (Linux allows 1 MiB without privileges).
constexpr int PIPE_BYTES = 1 << 20;
// After the child closed its end, how long its exit status may take to come.
constexpr double EXIT_SECONDS = 1.0;

struct Writer {
    std::vector<char>& out;
    void bytes(const void* p, std::size_t n) {
        const char* c = static_cast<const char*>(p);
        out.insert(out.end(), c, c + n);
    }
    template <class T> void put(const T& v) { bytes(&v, sizeof v); }
    template <class T> void array(const std::vector<T>& v) {
        put(std::uint64_t(v.size()));
        bytes(v.data(), v.size() * sizeof(T));
    }
};

using io::readExact; // llum/io/Subprocess.h

struct Reader {
    int fd;
    template <class T> T get() {
        T v{};
        if (!readExact(fd, &v, sizeof v))
            throw Error("--serve: a request ended early");
        return v;
    }
    template <class T> void array(std::vector<T>& v) {
        const auto n = get<std::uint64_t>();
        if (n > MAX_ELEMENTS)
            throw Error("--serve: a mesh of " + std::to_string(n) + " elements");
        v.resize(std::size_t(n));
        if (!readExact(fd, v.data(), v.size() * sizeof(T)))
            throw Error("--serve: a request ended early");
    }
};

void encode(const Scene& s, bool meshes, std::vector<char>& out) {
    Writer w{out};
    w.put(REQUEST);
    w.put(std::uint32_t(meshes));
    w.put(std::int32_t(s.image.width));
    w.put(std::int32_t(s.image.height));
    w.put(s.image.background);
    const Camera& c = s.camera;
    w.put(c.eye);
    w.put(c.target);
    w.put(c.up);
    w.put(std::uint32_t(c.projection));
    w.put(c.fovy);
    w.put(c.height);
    w.put(c.near);
    w.put(c.far);
    w.put(s.ambient);
    w.put(std::uint32_t(s.lights.size()));
    for (const Light& l : s.lights) {
        w.put(std::uint32_t(l.directional));
        w.put(std::uint32_t(l.space));
        w.put(l.position);
        w.put(l.direction);
        w.put(l.color);
        w.put(l.attenuation);
    }
    w.put(std::uint32_t(s.objects.size()));
    for (const Object& o : s.objects)
        w.put(o.transform);
    if (!meshes)
        return;
    for (const Object& o : s.objects) {
        const Mesh& m = o.mesh;
        w.array(m.positions);
        w.array(m.normals);
        w.array(m.ambient);
        w.array(m.diffuse);
        w.array(m.specular);
        w.array(m.shininess);
        w.array(m.indices);
    }
}

// One request into `s` (its meshes kept from the last request that had them). False when the
// caller closed its end between requests.
bool decode(Reader& r, Scene& s, bool& meshes) {
    std::uint32_t magic = 0;
    if (!readExact(r.fd, &magic, sizeof magic))
        return false;
    if (magic != REQUEST)
        throw Error("--serve: not a request");
    meshes = r.get<std::uint32_t>() != 0;
    s.image.width = r.get<std::int32_t>();
    s.image.height = r.get<std::int32_t>();
    if (s.image.width < 1 || s.image.height < 1 || s.image.width > MAX_SIZE ||
        s.image.height > MAX_SIZE)
        throw Error("--serve: an image of " + std::to_string(s.image.width) + "x" +
                    std::to_string(s.image.height));
    s.image.background = r.get<glm::vec3>();
    Camera& c = s.camera;
    c.eye = r.get<glm::vec3>();
    c.target = r.get<glm::vec3>();
    c.up = r.get<glm::vec3>();
    c.projection = Projection(r.get<std::uint32_t>());
    c.fovy = r.get<float>();
    c.height = r.get<float>();
    c.near = r.get<float>();
    c.far = r.get<float>();
    s.ambient = r.get<glm::vec3>();
    const auto lights = r.get<std::uint32_t>();
    if (lights > MAX_OBJECTS)
        throw Error("--serve: " + std::to_string(lights) + " lights");
    s.lights.resize(lights);
    for (Light& l : s.lights) {
        l.directional = r.get<std::uint32_t>() != 0;
        l.space = Space(r.get<std::uint32_t>());
        l.position = r.get<glm::vec3>();
        l.direction = r.get<glm::vec3>();
        l.color = r.get<glm::vec3>();
        l.attenuation = r.get<glm::vec3>();
    }
    const auto objects = r.get<std::uint32_t>();
    if (objects > MAX_OBJECTS || (!meshes && objects != s.objects.size()))
        throw Error("--serve: " + std::to_string(objects) + " objects, without their meshes");
    s.objects.resize(objects);
    for (Object& o : s.objects)
        o.transform = r.get<glm::mat4>();
    if (meshes)
        for (Object& o : s.objects) {
            Mesh& m = o.mesh;
            r.array(m.positions);
            r.array(m.normals);
            r.array(m.ambient);
            r.array(m.diffuse);
            r.array(m.specular);
            r.array(m.shininess);
            r.array(m.indices);
            const std::size_t n = m.positions.size();
            if (m.normals.size() != n || m.ambient.size() != n || m.diffuse.size() != n ||
                m.specular.size() != n || m.shininess.size() != n)
                throw Error("--serve: a mesh whose attributes differ in size");
            for (const std::uint32_t i : m.indices)
                if (i >= n)
                    throw Error("--serve: an index out of range");
        }
    return true;
}

} // namespace

int serveHere(const ShaderPair& pair, const CheckOptions& options, int in, int out) {
    try {
        gl::HeadlessContext context;
        StudentProgram program(pair, options);
        if (writeAll(out, &READY, sizeof READY) != 0)
            return 0;
        Scene scene;
        Reader reader{in};
        std::uint64_t version = 0;
        bool meshes = false;
        std::vector<char> answer;
        while (decode(reader, scene, meshes)) {
            version += meshes;
            const Image image = program.render(scene, version);
            answer.clear();
            Writer w{answer};
            w.put(IMAGE);
            w.put(std::int32_t(image.width));
            w.put(std::int32_t(image.height));
            if (writeAll(out, answer.data(), answer.size()) != 0 ||
                writeAll(out, image.pixels.data(), image.pixels.size()) != 0)
                return 0; // the caller has gone
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}

StudentServer::StudentServer(const ShaderPair& pair, const CheckOptions& options) {
    ::signal(SIGPIPE, SIG_IGN);
    const StudentFiles files = writeStudentFiles("llum-serve", pair, options);
    dir_ = files.dir;
    io::Subprocess::Spec spec;
    spec.argv = studentArguments("--serve", "", files);
    spec.in = spec.out = io::Subprocess::Stream::Pipe;
    spec.errFile = dir_ / "err.txt";
    spec.pipeBytes = PIPE_BYTES;
    spec.nonBlocking = true;
    try {
        process_ = std::make_unique<io::Subprocess>(spec);
    } catch (...) {
        std::error_code ec;
        fs::remove_all(dir_, ec);
        throw;
    }
}

StudentServer::~StudentServer() {
    process_.reset(); // its input closed, it is killed if it has not exited
    std::error_code ec;
    fs::remove_all(dir_, ec);
}

int StudentServer::pid() const {
    return process_->pid();
}

void StudentServer::fail(const std::string& why) {
    process_->kill();
    error_ = why;
    process_->closeIn();
    process_->closeOut();
}

void StudentServer::ended() {
    std::optional<io::ExitStatus> status = process_->poll();
    for (int i = 0; !status && i < int(EXIT_SECONDS * 200); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        status = process_->poll();
    }
    std::string why = readWholeFile(dir_ / "err.txt");
    while (!why.empty() && why.back() == '\n')
        why.pop_back();
    if (const auto cut = why.find('\n'); cut != std::string::npos)
        why.resize(cut);
    if (!status)
        why = "the student's program stopped answering" + (why.empty() ? "" : ": " + why);
    else if (status->signal != 0)
        why = "the driver crashed (signal " + std::to_string(status->signal) + ")";
    else if (why.empty())
        why = "the student's program exited with status " + std::to_string(status->code);
    fail(why);
}

bool StudentServer::send(const Scene& scene, std::uint64_t geometryVersion) {
    if (failed())
        return false;
    const bool meshes = geometryVersion == 0 || geometryVersion != sentGeometry_;
    outgoing_.clear();
    written_ = 0;
    encode(scene, meshes, outgoing_);
    sentGeometry_ = geometryVersion;
    waiting_ = true;
    incoming_.clear();
    sentAt_ = std::chrono::steady_clock::now();
    cpuAtSend_ = io::cpuSeconds(process_->pid());
    // As much as the pipe takes now (all of a request without meshes): the child starts
    // drawing while the caller does its own work.
    return writeSome();
}

bool StudentServer::writeSome() {
    while (written_ < outgoing_.size()) {
        const ssize_t n =
            ::write(process_->in(), outgoing_.data() + written_, outgoing_.size() - written_);
        if (n > 0) {
            written_ += std::size_t(n);
        } else if (n < 0 && errno == EINTR) {
            continue;
        } else if (n < 0 && errno == EAGAIN) {
            return true;
        } else {
            ended(); // EPIPE: it has gone
            return false;
        }
    }
    return true;
}

std::optional<Image> StudentServer::receive(double seconds, double setupSeconds,
                                            double wallSeconds) {
    if (failed() || !waiting_)
        return std::nullopt;
    // The limit is on what the process computes (a loaded machine makes a good frame wait, not
    // compute); the clock stops only a process that waits.
    const double limit = seconds + (answeredOnce_ ? 0.0 : setupSeconds);
    const auto deadline = sentAt_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(wallSeconds));
    // What comes back: READY once, before the first answer, then the header and the pixels.
    const std::size_t head = (answeredOnce_ ? 0 : sizeof READY) + 3 * sizeof(std::uint32_t);
    std::size_t need = head;
    Image image;
    for (;;) {
        if (incoming_.size() >= head && need == head) {
            std::uint32_t magic = 0, ready = READY;
            std::int32_t w = 0, h = 0;
            const char* p = incoming_.data();
            if (!answeredOnce_) {
                std::memcpy(&ready, p, sizeof ready);
                p += sizeof ready;
            }
            std::memcpy(&magic, p, sizeof magic);
            std::memcpy(&w, p + 4, sizeof w);
            std::memcpy(&h, p + 8, sizeof h);
            if (ready != READY || magic != IMAGE || w < 1 || h < 1 || w > MAX_SIZE ||
                h > MAX_SIZE) {
                fail("the student's program answered something that is no image");
                return std::nullopt;
            }
            image = Image(w, h);
            need = head + image.pixels.size();
            incoming_.reserve(need);
        }
        if (need > head && incoming_.size() >= need)
            break;
        const auto now = std::chrono::steady_clock::now();
        if (io::cpuSeconds(process_->pid()) - cpuAtSend_ > limit || now >= deadline) {
            char text[128];
            if (now >= deadline)
                std::snprintf(text, sizeof text,
                              "timed out: no image after %g s (the program draws nothing)",
                              wallSeconds);
            else
                std::snprintf(text, sizeof text,
                              "timed out: no image after %g s of CPU time (an endless loop?)",
                              limit);
            fail(text);
            return std::nullopt;
        }
        pollfd fds[2] = {{process_->out(), POLLIN, 0}, {process_->in(), POLLOUT, 0}};
        const bool writing = written_ < outgoing_.size();
        // Woken at least every 20 ms to read the process's CPU time again.
        const int ms = std::min<int>(
            20,
            int(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count()) + 1);
        if (::poll(fds, writing ? 2 : 1, ms) < 0 && errno != EINTR) {
            fail(std::string("poll: ") + std::strerror(errno));
            return std::nullopt;
        }
        if (writing && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t n =
                ::write(process_->in(), outgoing_.data() + written_, outgoing_.size() - written_);
            if (n > 0)
                written_ += std::size_t(n);
            else if (n < 0 && errno != EAGAIN && errno != EINTR) {
                ended(); // EPIPE: it has gone
                return std::nullopt;
            }
        }
        if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
            const std::size_t at = incoming_.size();
            const std::size_t want = std::max<std::size_t>(need - at, 1);
            incoming_.resize(at + want);
            const ssize_t n = ::read(process_->out(), incoming_.data() + at, want);
            incoming_.resize(at + std::size_t(std::max<ssize_t>(n, 0)));
            if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
                ended();
                return std::nullopt;
            }
        }
    }
    std::memcpy(image.pixels.data(), incoming_.data() + head, image.pixels.size());
    waiting_ = false;
    answeredOnce_ = true;
    return image;
}

} // namespace llum::check
