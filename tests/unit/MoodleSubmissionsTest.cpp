// A class's submissions as Moodle hands them over, without a GL context: Moodle's names, the
// pair chosen among a submission's files, archives unpacked safely, the grading worksheet
// read and written back byte for byte.
#include "check/MoodleWorksheet.h"
#include "check/Submissions.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace llum::check;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::path(LLUM_TEST_OUT_DIR) / "moodle-unit" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs a Python snippet (zipfile, tarfile: archives as a student's tools or an attacker
// write them); argv[1] is `dir`.
void python(const fs::path& dir, const std::string& code) {
    const fs::path script = dir / "make.py";
    write(script, "import sys, os, zipfile, tarfile, io, warnings\n"
                  "warnings.simplefilter('ignore')\nd = sys.argv[1]\n" +
                      code);
    const std::string cmd = "python3 '" + script.string() + "' '" + dir.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

bool hasNote(const std::vector<std::string>& notes, const std::string& part) {
    for (const std::string& n : notes)
        if (n.find(part) != std::string::npos)
            return true;
    return false;
}

std::string joined(const std::vector<std::string>& notes) {
    std::string s;
    for (const std::string& n : notes)
        s += n + "\n";
    return s;
}

} // namespace

TEST(MoodleNames, EveryLayoutMoodleWritesParses) {
    struct Case {
        const char* in;
        const char* name;
        const char* id;
        const char* plugin;
        const char* rest;
    };
    for (const Case& c : {
             Case{"Laia Serra_123456_assignsubmission_file", "Laia Serra", "123456", "file", ""},
             Case{"Laia Serra_123456_assignsubmission_file_", "Laia Serra", "123456", "file", ""},
             Case{"Participant_7654321_assignsubmission_file_", "Participant", "7654321", "file",
                  ""},
             Case{"Grup 3 (dimarts)_42_assignsubmission_file", "Grup 3 (dimarts)", "42", "file",
                  ""},
             Case{"Laia Serra_123456_assignsubmission_file_phong.frag", "Laia Serra", "123456",
                  "file", "phong.frag"},
             Case{"Laia Serra_123456_assignsubmission_file_entrega_phong.frag", "Laia Serra",
                  "123456", "file", "entrega_phong.frag"},
             Case{"Joan Pi_12_assignsubmission_file/shaders/a.vert", "Joan Pi", "12", "file",
                  "shaders/a.vert"},
             Case{"Laia Serra_123456_assignsubmission_onlinetext_onlinetext.html", "Laia Serra",
                  "123456", "onlinetext", "onlinetext.html"},
             Case{"Àngels Núñez_9_assignsubmission_file", "Àngels Núñez", "9", "file", ""},
         }) {
        const MoodleName m = parseMoodleName(c.in);
        ASSERT_TRUE(m.matched) << c.in;
        EXPECT_EQ(m.name, c.name) << c.in;
        EXPECT_EQ(m.id, c.id) << c.in;
        EXPECT_EQ(m.plugin, c.plugin) << c.in;
        EXPECT_EQ(m.rest, c.rest) << c.in;
    }
    for (const char* no : {"laia", "Laia Serra", "Laia Serra_123456", "_12_assignsubmission_file",
                           "Laia_x_assignsubmission_file", "Laia_12_assignsubmission_filex",
                           "Laia_12_assignsubmission_feedback", "Laia_12assignsubmission_file"})
        EXPECT_FALSE(parseMoodleName(no).matched) << no;
    // Linear: a long hostile name does not take long or blow the stack.
    std::string longName;
    for (int i = 0; i < 20000; ++i)
        longName += "_1_assignsubmission_";
    EXPECT_FALSE(parseMoodleName(longName).matched);
}

TEST(ChoosePair, TheStudentsPairIsTakenAndTheRestSaidWhy) {
    auto files = [](std::vector<std::string> names) {
        std::vector<SubmissionFile> f;
        for (const std::string& n : names)
            f.push_back({n, "/nowhere/" + n});
        return f;
    };
    // The plain case: no note.
    ChosenPair c = choosePair(files({"phong.vert", "phong.frag", "notes.txt"}), {});
    EXPECT_EQ(c.error, "");
    EXPECT_EQ(c.vertexShown, "phong.vert");
    EXPECT_EQ(c.fragmentShown, "phong.frag");
    EXPECT_EQ(c.note, "");
    // In a subfolder: taken, and said where.
    c = choosePair(files({"entrega/shaders/llum.vert", "entrega/shaders/llum.frag"}), {});
    EXPECT_EQ(c.vertexShown, "entrega/shaders/llum.vert");
    EXPECT_NE(c.note.find("took entrega/shaders/llum.vert and entrega/shaders/llum.frag"),
              std::string::npos)
        << c.note;
    // A copy by its name, an editor's file, macOS's metadata: left aside, each said why.
    c = choosePair(files({"phong.vert", "phong.frag", "phong_old.frag", "phong (1).vert",
                          ".phong.frag", "__MACOSX/._phong.vert", "phong.frag~", "phong.vert.bak"}),
                   {});
    EXPECT_EQ(c.error, "");
    EXPECT_EQ(c.vertexShown, "phong.vert");
    EXPECT_EQ(c.fragmentShown, "phong.frag");
    EXPECT_NE(c.note.find("phong_old.frag left aside: its name says it is a copy (old)"),
              std::string::npos)
        << c.note;
    EXPECT_NE(c.note.find("phong (1).vert left aside: its name says it is a copy (1)"),
              std::string::npos)
        << c.note;
    EXPECT_NE(c.note.find(".phong.frag: a hidden or an editor's file"), std::string::npos)
        << c.note;
    EXPECT_NE(c.note.find("__MACOSX/._phong.vert: macOS's"), std::string::npos) << c.note;
    EXPECT_NE(c.note.find("(of 2 .vert and 2 .frag)"), std::string::npos) << c.note;
    // One name wins over two that differ.
    c = choosePair(files({"a.vert", "b.vert", "b.frag"}), {});
    EXPECT_EQ(c.vertexShown, "b.vert");
    EXPECT_NE(c.note.find("a.vert left aside: the other pair has one name"), std::string::npos)
        << c.note;
    // Two pairs alike: no guess.
    c = choosePair(files({"a.vert", "a.frag", "b.vert", "b.frag"}), {});
    EXPECT_EQ(c.error.rfind("expected one .vert and one .frag, found 2 and 2 that cannot be told "
                            "apart: a.vert + a.frag; b.vert + b.frag",
                            0),
              0u)
        << c.error;
    EXPECT_TRUE(c.vertex.empty());
    // None.
    c = choosePair(files({"phong.vert", "phong.txt"}), {});
    EXPECT_EQ(c.error, "expected one .vert and one .frag, found 1 and 0");
    c = choosePair(files({"phong.vert", ".phong.frag"}), {});
    EXPECT_EQ(c.error, "expected one .vert and one .frag, found 1 and 0 (left aside: .phong.frag: "
                       "a hidden or an editor's file)");
}

TEST(ChoosePair, TheSkeletonLeftUnchangedIsNotTheStudents) {
    const fs::path d = freshDir("skeleton");
    const std::string vert = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const std::string frag = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    write(d / "esquelet" / "esquelet.vert", vert);
    write(d / "esquelet" / "esquelet.frag", frag);
    const std::vector<std::string> skeleton = readSkeleton(d / "esquelet");
    ASSERT_EQ(skeleton.size(), 2u);
    // The vertex shader unchanged (the exercise is the fragment's), the skeleton's fragment
    // shader left beside the student's: the student's is taken, the vertex shader is the
    // skeleton's.
    write(d / "s" / "esquelet.vert", vert);
    write(d / "s" / "esquelet.frag", frag);
    write(d / "s" / "phong.frag", frag + "// Difus()\n");
    std::vector<SubmissionFile> files = {{"esquelet.vert", d / "s" / "esquelet.vert"},
                                         {"esquelet.frag", d / "s" / "esquelet.frag"},
                                         {"phong.frag", d / "s" / "phong.frag"}};
    ChosenPair c = choosePair(files, skeleton);
    EXPECT_EQ(c.error, "");
    EXPECT_EQ(c.vertexShown, "esquelet.vert");
    EXPECT_EQ(c.fragmentShown, "phong.frag");
    EXPECT_NE(c.note.find("esquelet.vert is the skeleton's, unchanged (the only one)"),
              std::string::npos)
        << c.note;
    EXPECT_NE(c.note.find("esquelet.frag left aside: the skeleton's, unchanged"), std::string::npos)
        << c.note;
    // Without --skeleton the two pairs cannot be told apart... but one has one name.
    c = choosePair(files, {});
    EXPECT_EQ(c.fragmentShown, "esquelet.frag");
    // Nothing but the skeleton: no pair, said why.
    files.pop_back();
    c = choosePair(files, skeleton);
    EXPECT_EQ(c.error, "both shaders are the skeleton's, unchanged: nothing of the student's to "
                       "check");
}

#ifndef LLUM_NO_ARCHIVE_TESTS
TEST(Unpack, AnArchiveUnpacksInsideItsFolderOnlyAndNoLinkIsMade) {
    if (!canUnpackArchives())
        GTEST_SKIP() << "built without libarchive";
    const fs::path d = freshDir("unpack");
    python(d, R"(
z = zipfile.ZipFile(os.path.join(d, 'entrega.zip'), 'w', zipfile.ZIP_DEFLATED)
z.writestr('entrega/phong.vert', 'void main() {}\n')
z.writestr('entrega/phong.frag', 'void main() {}\n')
z.writestr('../../escapat.frag', 'zip slip\n')
z.writestr('/tmp/absolut.frag', 'absolute\n')
z.writestr('entrega\\windows.frag', 'backslash\n')
link = zipfile.ZipInfo('enllac.frag')
link.create_system = 3
link.external_attr = (0o120777 << 16)
z.writestr(link, '/etc/passwd')
z.writestr('entrega/phong.vert', 'twice\n')
z.close()
t = tarfile.open(os.path.join(d, 'entrega.tar.gz'), 'w:gz')
def add(name, data, kind=tarfile.REGTYPE, target=''):
    i = tarfile.TarInfo(name)
    i.type = kind
    i.linkname = target
    i.size = len(data)
    t.addfile(i, io.BytesIO(data))
add('a/llum.vert', b'void main() {}\n')
add('a/enllac', b'', tarfile.SYMTYPE, '/etc')
add('a/enllac/passwd.frag', b'through the link\n')
add('a/dur.frag', b'', tarfile.LNKTYPE, 'a/llum.vert')
add('a/fifo', b'', tarfile.FIFOTYPE)
add('a/../../fora.frag', b'out\n')
t.close()
)");
    std::vector<std::string> notes;
    fs::create_directories(d / "z");
    unpackArchive(d / "entrega.zip", d / "z", submissionUnpackLimits(), notes);
    EXPECT_EQ(read(d / "z" / "entrega" / "phong.vert"), "void main() {}\n");
    EXPECT_TRUE(fs::is_regular_file(d / "z" / "entrega" / "phong.frag"));
    EXPECT_TRUE(fs::is_regular_file(d / "z" / "entrega" / "windows.frag"));
    EXPECT_FALSE(fs::exists(d.parent_path() / "escapat.frag"));
    EXPECT_FALSE(fs::exists(d / "escapat.frag"));
    EXPECT_FALSE(fs::exists("/tmp/absolut.frag"));
    EXPECT_FALSE(fs::exists(fs::symlink_status(d / "z" / "enllac.frag")));
    EXPECT_TRUE(hasNote(notes, "../../escapat.frag: a path out of the archive's folder (..)"))
        << joined(notes);
    EXPECT_TRUE(hasNote(notes, "/tmp/absolut.frag: an absolute path")) << joined(notes);
    EXPECT_TRUE(hasNote(notes, "enllac.frag: a symbolic link: not followed")) << joined(notes);
    EXPECT_TRUE(hasNote(notes, "entrega/phong.vert: twice in the archive: the first kept"))
        << joined(notes);
    std::size_t count = 0;
    for (const auto& e : fs::recursive_directory_iterator(d / "z")) {
        EXPECT_FALSE(e.is_symlink()) << e.path();
        count += e.is_regular_file();
    }
    EXPECT_EQ(count, 3u);

    notes.clear();
    fs::create_directories(d / "t");
    unpackArchive(d / "entrega.tar.gz", d / "t", submissionUnpackLimits(), notes);
    EXPECT_TRUE(fs::is_regular_file(d / "t" / "a" / "llum.vert"));
    EXPECT_FALSE(fs::is_symlink(fs::symlink_status(d / "t" / "a" / "enllac")));
    EXPECT_FALSE(fs::exists(fs::symlink_status(d / "t" / "a" / "dur.frag")));
    EXPECT_FALSE(fs::exists(d / "fora.frag"));
    EXPECT_TRUE(hasNote(notes, "a/enllac: a symbolic link: not followed")) << joined(notes);
    EXPECT_TRUE(hasNote(notes, "a/dur.frag: a hard link: not followed")) << joined(notes);
    EXPECT_TRUE(hasNote(notes, "a/fifo: not a regular file or a folder")) << joined(notes);
    EXPECT_TRUE(hasNote(notes, "a/../../fora.frag: a path out of")) << joined(notes);
    // The entry under the link is a file in a folder of llum's own, never /etc's.
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(d / "t" / "a" / "enllac" / "passwd.frag")));
    EXPECT_TRUE(fs::is_directory(fs::symlink_status(d / "t" / "a" / "enllac")));
}

TEST(Unpack, AZipBombAndTooManyEntriesStopAtTheLimits) {
    if (!canUnpackArchives())
        GTEST_SKIP() << "built without libarchive";
    const fs::path d = freshDir("bomb");
    python(d, R"(
z = zipfile.ZipFile(os.path.join(d, 'bomba.zip'), 'w', zipfile.ZIP_DEFLATED)
z.writestr('zeros.frag', b'\0' * (8 << 20))
z.close()
z = zipfile.ZipFile(os.path.join(d, 'molts.zip'), 'w', zipfile.ZIP_DEFLATED)
for i in range(150):
    z.writestr('f%d.frag' % i, 'x')
z.close()
open(os.path.join(d, 'fals.zip'), 'w').write('not a zip at all\n')
os.symlink(os.path.join(d, 'molts.zip'), os.path.join(d, 'enllac.zip'))
)");
    EXPECT_LT(fs::file_size(d / "bomba.zip"), 100000u);
    std::vector<std::string> notes;
    fs::create_directories(d / "b");
    try {
        unpackArchive(d / "bomba.zip", d / "b", {1 << 20, 100}, notes);
        ADD_FAILURE() << "no limit";
    } catch (const llum::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("bomba.zip: unpacks to more than 1 MiB"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_LE(fs::file_size(d / "b" / "zeros.frag"), std::uintmax_t(1 << 20));
    fs::create_directories(d / "m");
    try {
        unpackArchive(d / "molts.zip", d / "m", {1 << 20, 100}, notes);
        ADD_FAILURE() << "no limit";
    } catch (const llum::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("molts.zip: more than 100 entries"), std::string::npos)
            << e.what();
    }
    try {
        unpackArchive(d / "fals.zip", d / "m", {1 << 20, 100}, notes);
        ADD_FAILURE() << "read";
    } catch (const llum::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("fals.zip: not an archive llum reads"),
                  std::string::npos)
            << e.what();
    }
    try {
        unpackArchive(d / "enllac.zip", d / "m", {1 << 20, 1000}, notes);
        ADD_FAILURE() << "followed";
    } catch (const llum::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot read the archive enllac.zip"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Unpack, ASubmissionsSubfoldersAndArchivesAreSearched) {
    if (!canUnpackArchives())
        GTEST_SKIP() << "built without libarchive";
    const fs::path d = freshDir("search");
    write(d / "s" / "llegeix-me.txt", "hola\n");
    write(d / "s" / "antic" / "a" / "b" / "c" / "d" / "e" / "f" / "g" / "h" / "fons.frag", "x");
    python(d, R"(
z = zipfile.ZipFile(os.path.join(d, 's', 'entrega.zip'), 'w')
z.writestr('shaders/phong.vert', 'v\n')
z.writestr('shaders/phong.frag', 'f\n')
z.writestr('dins.zip', 'an archive in an archive is not unpacked again')
z.close()
os.symlink('/etc', os.path.join(d, 's', 'etc'))
)");
    const fs::path scratch = d / "scratch";
    fs::create_directories(scratch);
    std::vector<std::string> notes;
    const std::vector<SubmissionFile> files = submissionFiles(d / "s", false, scratch, notes);
    std::vector<std::string> shown;
    for (const SubmissionFile& f : files)
        shown.push_back(f.shown);
    EXPECT_EQ(shown,
              (std::vector<std::string>{"entrega.zip:dins.zip", "entrega.zip:shaders/phong.frag",
                                        "entrega.zip:shaders/phong.vert", "llegeix-me.txt"}))
        << joined(shown);
    EXPECT_TRUE(hasNote(notes, "etc: a symbolic link: not followed")) << joined(notes);
    EXPECT_TRUE(hasNote(notes, "antic/a/b/c/d/e/f/g: more than 8 folders deep")) << joined(notes);
    for (const SubmissionFile& f : files)
        if (f.shown.rfind("entrega.zip:", 0) == 0)
            EXPECT_EQ(f.path.string().rfind(scratch.string(), 0), 0u) << f.path;
    const ChosenPair c = choosePair(files, {});
    EXPECT_EQ(c.vertexShown, "entrega.zip:shaders/phong.vert");
    EXPECT_EQ(read(c.fragment), "f\n");
}
#endif

TEST(MoodleWorksheet, ReadAndWrittenBackColumnForColumn) {
    const fs::path in = fs::path(LLUM_TEST_DATA_DIR) / "moodle" / "worksheet.csv";
    const std::string original = read(in);
    const MoodleWorksheet sheet = readMoodleWorksheet(in);
    EXPECT_EQ(sheet.bom, "\xEF\xBB\xBF");
    ASSERT_EQ(sheet.records.size(), 5u);
    EXPECT_EQ(sheet.identifier, 0);
    EXPECT_EQ(sheet.grade, 4);
    EXPECT_EQ(sheet.feedback, 9);
    EXPECT_EQ(sheet.records[2].fields[9].value, "Revisa la normal, \"N\", a Difus()");
    EXPECT_EQ(sheet.records[1].fields[7].value, "dilluns, 14 desembre 2026, 10:03");
    EXPECT_EQ(identifierDigits("Participant 100002"), "100002");
    EXPECT_EQ(identifierDigits("Participant"), "");
    // Nothing to write: the file as it was, to the byte.
    EXPECT_EQ(writeMoodleWorksheet(sheet, {}), original);
    // Two participants graded (one with a blank grade: left as read), one not in the class.
    std::vector<std::string> matched;
    const std::string out = writeMoodleWorksheet(
        sheet,
        {{"100001", {"10.00", "llum check: pass"}},
         {"100002", {"2.50", "llum check: fail; light-not-in-eye-space: \"L\", at line 12"}},
         {"100005", {"", "=llum check: error: expected one .vert and one .frag, found 0 and 0"}},
         {"424242", {"9.00", "nobody"}}},
        &matched);
    EXPECT_EQ(matched, (std::vector<std::string>{"100001", "100002", "100005"}));
    // The expected bytes, line by line: only the Grade and Feedback fields differ.
    std::istringstream lines(original);
    std::string line, expected;
    for (int n = 0; std::getline(lines, line); ++n) {
        if (n == 1)
            line = "\"Participant 100001\",\"Laia Serra\",laia.serra@example.cat,\"Tramès per a "
                   "qualificar\",10.00,10.00,Sí,\"dilluns, 14 desembre 2026, 10:03\",-,llum "
                   "check: pass";
        if (n == 2)
            line = "\"Participant 100002\",\"Pau Ferrer\",pau.ferrer@example.cat,\"Tramès per a "
                   "qualificar\",2.50,10.00,Sí,\"dimarts, 15 desembre 2026, 23:59\",\"dimecres, "
                   "16 desembre 2026, 09:12\",\"llum check: fail; light-not-in-eye-space: "
                   "\"\"L\"\", at line 12\"";
        if (n == 3)
            line = "\"Participant 100005\",\"Marc Soler\",marc.soler@example.cat,\"Tramès per a "
                   "qualificar\",,10.00,Sí,\"dimarts, 15 desembre 2026, 18:40\",-,\"'=llum "
                   "check: error: expected one .vert and one .frag, found 0 and 0\"";
        expected += line + "\n";
    }
    EXPECT_EQ(out, expected);
}

TEST(MoodleWorksheet, CrLfLocalisedHeadersAndBadFilesAreHandled) {
    const fs::path d = freshDir("worksheet");
    write(d / "ca.csv", "Identificador,\"Nom complet\",Qualificació,\"Comentaris de "
                        "retroacció\"\r\n\"Participant 7\",\"Anna Puig\",,\r\n");
    // Moodle's Catalan and Spanish headers are known (the Catalan pack's trailing period too).
    const MoodleWorksheet ca = readMoodleWorksheet(d / "ca.csv");
    EXPECT_EQ(ca.identifier, 0);
    EXPECT_EQ(ca.grade, 2);
    EXPECT_EQ(ca.feedback, 3);
    EXPECT_EQ(ca.bom, "");
    EXPECT_EQ(writeMoodleWorksheet(ca, {{"7", {"8.00", "bé"}}}),
              "Identificador,\"Nom complet\",Qualificació,\"Comentaris de "
              "retroacció\"\r\n\"Participant 7\",\"Anna Puig\",8.00,bé\r\n");
    write(d / "ca-period.csv", "\xEF\xBB\xBFIdentificador,Estat,Qualificació,\"Darrera "
                               "modificació (qualificació)\",\"Comentaris de retroacció.\"\n");
    const MoodleWorksheet caPeriod = readMoodleWorksheet(d / "ca-period.csv");
    EXPECT_EQ(caPeriod.bom, "\xEF\xBB\xBF");
    EXPECT_EQ(caPeriod.feedback, 4);
    write(d / "es.csv", "Identificador,\"Nombre completo\",\"Comentarios de "
                        "retroalimentación\",Calificación\n\"Participante 9\",\"Pau Roig\",,\n");
    const MoodleWorksheet es = readMoodleWorksheet(d / "es.csv");
    EXPECT_EQ(es.identifier, 0);
    EXPECT_EQ(es.grade, 3);
    EXPECT_EQ(es.feedback, 2);
    EXPECT_EQ(writeMoodleWorksheet(es, {{"9", {"4.50", "falta normalitzar"}}}),
              "Identificador,\"Nombre completo\",\"Comentarios de retroalimentación\","
              "Calificación\n\"Participante 9\",\"Pau Roig\",falta normalitzar,4.50\n");
    // Another language: refused by name, until --moodle-columns names its headers; names given
    // are the only ones then.
    write(d / "de.csv", "Identifikator,\"Vollständiger Name\",Bewertung,Feedback als Kommentar\n");
    try {
        readMoodleWorksheet(d / "de.csv");
        ADD_FAILURE() << "a German worksheet read without --moodle-columns";
    } catch (const llum::ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("no column \"Identifier\" (the headers read: "
                                             "Identifikator, Vollständiger Name, Bewertung, "
                                             "Feedback als Kommentar;"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(
        readMoodleWorksheet(d / "de.csv",
                            parseWorksheetColumns("Identifikator,Bewertung,Feedback als Kommentar"))
            .grade,
        2);
    EXPECT_THROW(readMoodleWorksheet(d / "ca.csv", parseWorksheetColumns("A,Qualificació,C")),
                 llum::ParseError);
    const MoodleWorksheet sheet = readMoodleWorksheet(
        d / "ca.csv", parseWorksheetColumns("Identificador,Qualificació,Comentaris de retroacció"));
    EXPECT_EQ(sheet.grade, 2);
    write(d / "short.csv", "Identifier,Grade,Feedback comments\nParticipant 1,2\n");
    EXPECT_THROW(readMoodleWorksheet(d / "short.csv"), llum::ParseError);
    write(d / "open.csv", "Identifier,Grade,Feedback comments\n\"Participant 1,2,3\n");
    try {
        readMoodleWorksheet(d / "open.csv");
        ADD_FAILURE();
    } catch (const llum::ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("open.csv:2: a quoted field is never closed"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(parseWorksheetColumns("A,B"), llum::UsageError);
    EXPECT_THROW(parseWorksheetColumns("A,,C"), llum::UsageError);
}
