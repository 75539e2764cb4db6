// The catalogue of llum's messages in English, Catalan and Spanish.
#include "llum/core/Messages.h"

#include <stdexcept>

namespace llum {

namespace {

struct Entry {
    const char* id;
    const char* en;
    const char* ca;
    const char* es;
};

// Ids are stable (scripts and tests match them); the texts may be reworded.
const Entry CATALOGUE[] = {
    // A check's verdict, as the report and the feedback name it.
    {"verdict.pass", "pass", "correcte", "correcto"},
    {"verdict.fail", "fail", "incorrecte", "incorrecto"},
    {"verdict.error", "error", "error", "error"},
    {"verdict.no-pair", "no pair", "sense parell", "sin par"},
    {"verdict.inconclusive", "inconclusive", "no concloent", "no concluyente"},
    // The class report (report.html).
    {"report.submissions", "{1} submissions", "{1} trameses", "{1} entregas"},
    {"report.grades", "Grades", "Qualificacions", "Calificaciones"},
    {"report.out-of", "out of {1}", "sobre {1}", "sobre {1}"},
    {"report.no-grade-bin", "none", "cap", "ninguna"},
    {"report.frequent", "Most frequent mistakes", "Errors més freqüents", "Errores más frecuentes"},
    {"report.frequent-hint", "students; a click filters the table",
     "estudiants; un clic filtra la taula", "estudiantes; un clic filtra la tabla"},
    {"report.look-first", "Look at these first", "Mireu aquests primer", "Revise estos primero"},
    {"report.none", "none", "cap", "ninguno"},
    {"report.students", "Students", "Estudiants", "Estudiantes"},
    {"report.filter", "filter: a name, a mistake, a probe", "filtre: un nom, un error, una prova",
     "filtro: un nombre, un error, una prueba"},
    {"report.shown", "{1} of {2} shown", "{1} de {2} mostrats", "{1} de {2} mostrados"},
    {"report.left-out",
     "Left out of the download:", "Deixat fora de la descàrrega:", "Dejado fuera de la descarga:"},
    {"column.student", "student", "estudiant", "estudiante"},
    {"column.grade", "grade", "nota", "nota"},
    {"column.verdict", "verdict", "resultat", "resultado"},
    {"column.stage", "stage", "etapa", "etapa"},
    {"column.mistakes", "mistakes", "errors", "errores"},
    {"column.probes", "probes", "proves", "pruebas"},
    {"column.time", "time", "temps", "tiempo"},
    // A student's page.
    {"page.back", "the class", "la classe", "la clase"},
    {"page.participant", "participant {1}", "participant {1}", "participante {1}"},
    {"page.no-grade", "no grade", "sense nota", "sin nota"},
    {"page.by-hand", "graded by hand", "es qualifica a mà", "se califica a mano"},
    {"page.compile-error", "Compile error", "Error de compilació", "Error de compilación"},
    {"page.mistakes", "Mistakes", "Errors", "Errores"},
    {"page.probes", "Probes", "Proves", "Pruebas"},
    {"page.probes-hint", "Each probe: the student's image, llum's reference, their difference.",
     "Cada prova: la imatge de l'estudiant, la referència de llum, la diferència.",
     "Cada prueba: la imagen del estudiante, la referencia de llum, la diferencia."},
    {"page.student", "student", "estudiant", "estudiante"},
    {"page.reference", "reference", "referència", "referencia"},
    {"page.difference", "difference", "diferència", "diferencia"},
    {"page.not-run", "not run: {1}", "no executades: {1}", "no ejecutadas: {1}"},
    {"page.shaders", "The shaders as checked", "Els shaders tal com s'han comprovat",
     "Los shaders tal como se comprobaron"},
    // The feedback a student reads (Moodle's comment).
    {"feedback.probes-fail", "probes that fail: {1}", "proves que fallen: {1}",
     "pruebas que fallan: {1}"},
    {"feedback.graded-by", "graded by {1}", "qualificat segons {1}", "calificado según {1}"},
    {"feedback.at", "at {1}", "a {1}", "en {1}"},
    // What each mistake means, in a sentence (the diagnosis's own text has the details).
    {"mistake.per-vertex", "lighting computed in the vertex shader",
     "il·luminació calculada al vertex shader", "iluminación calculada en el vertex shader"},
    {"mistake.per-fragment", "lighting computed in the fragment shader",
     "il·luminació calculada al fragment shader", "iluminación calculada en el fragment shader"},
    {"mistake.light-not-in-eye-space", "the light's position is not taken to eye space (SCO)",
     "la posició del focus no es passa a SCO", "la posición del foco no se pasa a SCO"},
    {"mistake.light-times-model", "the light's position is multiplied by the model transform",
     "la posició del focus es multiplica per la transformació de model (TG)",
     "la posición del foco se multiplica por la transformación de modelo (TG)"},
    {"mistake.normal-not-renormalized",
     "the interpolated normal is not normalised again in the fragment shader",
     "la normal interpolada no es torna a normalitzar al fragment shader",
     "la normal interpolada no se vuelve a normalizar en el fragment shader"},
    {"mistake.normal-matrix", "the normals are not transformed by the NormalMatrix",
     "les normals no es transformen amb la NormalMatrix",
     "las normales no se transforman con la NormalMatrix"},
    {"mistake.specular-without-gate", "the specular term is not gated by N.L > 0",
     "el terme especular no està condicionat a N.L > 0",
     "el término especular no está condicionado a N.L > 0"},
    {"mistake.ambient-per-light", "the ambient term is added once per light",
     "el terme ambient se suma un cop per focus", "el término ambiente se suma una vez por foco"},
    {"mistake.wrong-formula", "a term of the lighting formula is wrong",
     "un terme de la fórmula d'il·luminació és incorrecte",
     "un término de la fórmula de iluminación es incorrecto"},
    {"mistake.no-light", "the light's colour is 0 in the shader",
     "el color del focus és 0 al shader", "el color del foco es 0 en el shader"},
    {"mistake.wrong-stage", "the lighting is computed in a stage the exercise does not ask for",
     "la il·luminació es calcula a l'etapa que l'exercici no demana",
     "la iluminación se calcula en la etapa que el ejercicio no pide"},
    {"mistake.compile-error", "the shaders do not compile or link",
     "els shaders no compilen o no enllacen", "los shaders no compilan o no enlazan"},
    {"mistake.timeout", "a render timed out (an endless loop in the shader?)",
     "un dibuix ha excedit el temps (un bucle infinit al shader?)",
     "un dibujo ha excedido el tiempo (¿un bucle infinito en el shader?)"},
};

const Entry* find(std::string_view id) {
    for (const Entry& e : CATALOGUE)
        if (id == e.id)
            return &e;
    return nullptr;
}

} // namespace

std::optional<Language> parseLanguage(std::string_view code) {
    if (code == "en")
        return Language::English;
    if (code == "ca")
        return Language::Catalan;
    if (code == "es")
        return Language::Spanish;
    return std::nullopt;
}

const char* languageCode(Language language) {
    switch (language) {
    case Language::Catalan:
        return "ca";
    case Language::Spanish:
        return "es";
    default:
        return "en";
    }
}

bool hasMessage(std::string_view id) {
    return find(id) != nullptr;
}

std::string message(std::string_view id, Language language, const std::vector<std::string>& args) {
    const Entry* e = find(id);
    if (!e)
        throw std::out_of_range("no message \"" + std::string(id) + "\" in llum's catalogue");
    std::string text = language == Language::Catalan   ? e->ca
                       : language == Language::Spanish ? e->es
                                                       : e->en;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string key = "{" + std::to_string(i + 1) + "}";
        for (std::size_t at = text.find(key); at != std::string::npos;
             at = text.find(key, at + args[i].size()))
            text.replace(at, key.size(), args[i]);
    }
    return text;
}

std::vector<std::string> messageIds() {
    std::vector<std::string> ids;
    for (const Entry& e : CATALOGUE)
        ids.push_back(e.id);
    return ids;
}

} // namespace llum
