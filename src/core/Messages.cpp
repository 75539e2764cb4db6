// The catalogue of llum's messages in English, Catalan and Spanish.
#include "llum/Messages.h"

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
    // ---- The batch's report, its student pages and its feedback (issue 23, report2) ----
    // The trace at a failing probe's worst pixel, on the student's page.
    {"trace.title", "The trace at each failing probe's worst pixel",
     "La traça al píxel pitjor de cada prova que falla",
     "La traza en el peor píxel de cada prueba que falla"},
    {"trace.hint",
     "Your program's values at the pixel farthest from the reference: each statement that ran, "
     "the values it computed and the lecture's quantity each equals.",
     "Els valors del vostre programa al píxel més allunyat de la referència: cada sentència "
     "executada, els valors que ha calculat i la magnitud de teoria a què és igual cadascun.",
     "Los valores de vuestro programa en el píxel más alejado de la referencia: cada sentencia "
     "ejecutada, los valores que ha calculado y la magnitud de teoría a la que es igual cada uno."},
    {"trace.link", "trace at the worst pixel", "traça al píxel pitjor", "traza en el peor píxel"},
    {"trace.at", "Pixel ({1}, {2}).", "Píxel ({1}, {2}).", "Píxel ({1}, {2})."},
    {"trace.colours", "Student {1}, reference {2}.", "Estudiant {1}, referència {2}.",
     "Estudiante {1}, referencia {2}."},
    {"trace.departure", "The first value that leaves the reference: {2} at {1}.",
     "El primer valor que s'allunya de la referència: {2} a {1}.",
     "El primer valor que se aleja de la referencia: {2} en {1}."},
    {"trace.no-departure", "Every value traced equals one of the reference's quantities.",
     "Cada valor traçat és igual a una magnitud de la referència.",
     "Cada valor trazado es igual a una magnitud de la referencia."},
    {"trace.departs", "leaves the reference here", "aquí s'allunya de la referència",
     "aquí se aleja de la referencia"},
    {"trace.vertex", "Vertex shader, at the triangle's first corner:",
     "Vertex shader, al primer vèrtex del triangle:",
     "Vertex shader, en el primer vértice del triángulo:"},
    {"trace.background", "No fragment of the program there (the background).",
     "Cap fragment del programa en aquest píxel (el fons).",
     "Ningún fragmento del programa en ese píxel (el fondo)."},
    {"trace.other-pixel",
     "The trace drew another colour there than the probe's image: its values are not shown.",
     "La traça hi ha dibuixat un color diferent del de la imatge de la prova: no se'n mostren "
     "els valors.",
     "La traza ha dibujado allí un color distinto del de la imagen de la prueba: no se muestran "
     "sus valores."},
    // Every diagnosis id's sentence (docs/check.md), beside the ones above.
    {"mistake.stage-unknown", "whether the lighting is per vertex or per fragment cannot be told",
     "no es pot saber si la il·luminació és per vèrtex o per fragment",
     "no se puede saber si la iluminación es por vértice o por fragmento"},
    {"mistake.light-as-direction", "the light's position itself, normalised, is used as L",
     "la mateixa posició del focus, normalitzada, s'usa com a L",
     "la misma posición del foco, normalizada, se usa como L"},
    {"mistake.light-w-zero", "the light's position is transformed as a direction (w = 0)",
     "la posició del focus es transforma com una direcció (w = 0)",
     "la posición del foco se transforma como una dirección (w = 0)"},
    {"mistake.light-times-model-only",
     "the light's position is multiplied by the model transform (TG) alone",
     "la posició del focus es multiplica només per la transformació de model (TG)",
     "la posición del foco se multiplica solo por la transformación de modelo (TG)"},
    {"mistake.reflect-wrong-sign", "R is reflect(L, N): reflect takes the incoming direction, -L",
     "R és reflect(L, N): reflect rep la direcció incident, -L",
     "R es reflect(L, N): reflect recibe la dirección incidente, -L"},
    {"mistake.normal-not-transformed", "the normal stays in model space (no NormalMatrix)",
     "la normal es queda a l'espai del model (sense NormalMatrix)",
     "la normal se queda en el espacio del modelo (sin NormalMatrix)"},
    {"mistake.view-from-model-vertex",
     "the vector to the eye (v) is computed from the vertex in model space",
     "el vector cap a l'observador (v) es calcula amb el vèrtex a l'espai del model",
     "el vector hacia el observador (v) se calcula con el vértice en el espacio del modelo"},
    {"mistake.view-wrong-sign", "the vector to the eye (v) points away from the eye",
     "el vector cap a l'observador (v) apunta en sentit contrari",
     "el vector hacia el observador (v) apunta en sentido contrario"},
    {"mistake.ambient-without-ka", "the ambient term is Ia alone, without ka",
     "el terme ambient és només Ia, sense ka", "el término ambiente es solo Ia, sin ka"},
    {"mistake.wrong-exponent", "the specular exponent is not the material's shininess",
     "l'exponent especular no és la brillantor (shininess) del material",
     "el exponente especular no es el brillo (shininess) del material"},
    {"mistake.no-specular", "the specular term is missing", "falta el terme especular",
     "falta el término especular"},
    {"mistake.no-ambient", "the ambient term is missing", "falta el terme ambient",
     "falta el término ambiente"},
    {"mistake.no-diffuse", "the diffuse term is missing", "falta el terme difús",
     "falta el término difuso"},
    {"mistake.ambient-diffuse-twice", "the ambient and diffuse terms are counted twice",
     "els termes ambient i difús es compten dues vegades",
     "los términos ambiente y difuso se cuentan dos veces"},
    {"mistake.uninitialised-variable", "a local variable is read before anything is assigned to it",
     "es llegeix una variable local abans d'assignar-li cap valor",
     "se lee una variable local antes de asignarle ningún valor"},
    {"mistake.specular-other-colour", "the specular term is not lit by the light's colour",
     "el terme especular no té el color del focus",
     "el término especular no tiene el color del foco"},
    {"mistake.light-interpolated",
     "L is normalised per vertex and interpolated into the fragment shader",
     "L es normalitza per vèrtex i s'interpola al fragment shader",
     "L se normaliza por vértice y se interpola en el fragment shader"},
    // The grading line (the report, the feedback): which exercise and rubric gave the grades.
    {"grading.exercise", "exercise {1}", "exercici {1}", "ejercicio {1}"},
    {"grading.no-exercise", "no exercise", "sense exercici", "sin ejercicio"},
    {"grading.default-rubric", "the default rubric", "la rúbrica per defecte",
     "la rúbrica por defecto"},
    {"grading.its-rubric", "its rubric", "la seva rúbrica", "su rúbrica"},
    {"grading.simple",
     "{1}, {2} (max {3}: a pass {3}, a fail up to {4} by the probes that pass, a compile error "
     "{5})",
     "{1}, {2} (màxim {3}: un correcte {3}, un incorrecte fins a {4} segons les proves que passen, "
     "un error de compilació {5})",
     "{1}, {2} (máximo {3}: un correcto {3}, un incorrecto hasta {4} según las pruebas que pasan, "
     "un error de compilación {5})"},
    {"grading.by-probes",
     "{1}, its rubric (max {2}: a pass {2}; a fail: its probes that pass{3}; each mistake "
     "named{4}, a compile error {5})",
     "{1}, la seva rúbrica (màxim {2}: un correcte {2}; un incorrecte: les seves proves que "
     "passen{3}; cada error detectat{4}, un error de compilació {5})",
     "{1}, su rúbrica (máximo {2}: un correcto {2}; un incorrecto: sus pruebas que pasan{3}; "
     "cada error detectado{4}, un error de compilación {5})"},
    {"grading.by-mistakes",
     "{1}, its rubric (max {2}: a pass {2}; a fail: {2} less its mistakes' points (with none of "
     "them named: up to {3} by the probes that pass); each mistake named{4}, a compile error {5})",
     "{1}, la seva rúbrica (màxim {2}: un correcte {2}; un incorrecte: {2} menys els punts dels "
     "seus errors (sense cap error detectat: fins a {3} segons les proves que passen); cada error "
     "detectat{4}, un error de compilació {5})",
     "{1}, su rúbrica (máximo {2}: un correcto {2}; un incorrecto: {2} menos los puntos de sus "
     "errores (sin ningún error detectado: hasta {3} según las pruebas que pasan); cada error "
     "detectado{4}, un error de compilación {5})"},
    {"grading.none", ": none", ": cap", ": ninguno"},
    {"grading.grades", "Grades: {1}.", "Notes: {1}.", "Notas: {1}."},
    // Why a row has no check (report.csv's error, the feedback, the pages).
    {"reason.expected-pair", "expected one .vert and one .frag, found {1} and {2}",
     "s'esperava un .vert i un .frag, n'hi ha {1} i {2}",
     "se esperaba un .vert y un .frag, hay {1} y {2}"},
    {"reason.left-aside", "{1} (left aside: {2})", "{1} (deixats de banda: {2})",
     "{1} (dejados de lado: {2})"},
    {"reason.cannot-tell", "{1} that cannot be told apart: {2}",
     "{1} que no es poden distingir: {2}", "{1} que no se pueden distinguir: {2}"},
    {"reason.skeleton",
     "both shaders are the skeleton's, unchanged: nothing of the student's to check",
     "els dos shaders són els de l'esquelet, sense canvis: no hi ha res de l'estudiant per "
     "comprovar",
     "los dos shaders son los del esqueleto, sin cambios: no hay nada del estudiante que "
     "comprobar"},
    {"reason.budget", "took longer than {1} s in all (the submission's budget); stopped",
     "ha trigat més de {1} s en total (el temps de la tramesa); aturat",
     "ha tardado más de {1} s en total (el tiempo de la entrega); detenido"},
    {"reason.own-error", "llum's own error, not the student's: {1}",
     "error del mateix llum, no de l'estudiant: {1}",
     "error del propio llum, no del estudiante: {1}"},
    {"reason.interrupted", "not checked: the batch was interrupted",
     "no comprovat: la comprovació de la classe es va interrompre",
     "no comprobado: la comprobación de la clase se interrumpió"},
    {"reason.no-archives",
     "{1}: an archive; this llum was built without libarchive: unpack it first",
     "{1}: un arxiu comprimit; aquest llum es va compilar sense libarchive: descomprimiu-lo abans",
     "{1}: un archivo comprimido; este llum se compiló sin libarchive: descomprimidlo antes"},
    {"reason.swapped", "the files are the wrong way round: {1}",
     "els fitxers estan intercanviats: {1}", "los ficheros están intercambiados: {1}"},
    {"reason.link", "a symbolic link{1} that cannot be followed",
     "un enllaç simbòlic{1} que no es pot seguir", "un enlace simbólico{1} que no se puede seguir"},
    // What the report and the pages say besides (report.html, students/*/index.html).
    {"report.look-own-error", "llum's own error: check it by hand",
     "error del mateix llum: reviseu-ho a mà", "error del propio llum: revisadlo a mano"},
    {"report.look-inconclusive", "inconclusive: no probe could run",
     "no concloent: no s'ha pogut executar cap prova",
     "no concluyente: no se ha podido ejecutar ninguna prueba"},
    {"report.look-stage", "the stage could not be told", "no s'ha pogut saber l'etapa",
     "no se ha podido saber la etapa"},
    {"report.look-unsure", "llum is not sure of {1} ({2})", "llum no n'està segur: {1} ({2})",
     "llum no está seguro: {1} ({2})"},
    {"report.look-grade", "grade {1}, the usual grade with these mistakes {2}",
     "nota {1}, la nota habitual amb aquests errors {2}",
     "nota {1}, la nota habitual con estos errores {2}"},
    {"report.bin-title", "{1} with a grade in {2}", "{1} amb una nota a {2}",
     "{1} con una nota en {2}"},
    {"report.bin-none-title", "{1} without a grade", "{1} sense nota", "{1} sin nota"},
    {"report.compile-error", "compile error", "error de compilació", "error de compilación"},
    {"page.nearest", "nearest of llum's variants: {1}", "la variant de llum més propera: {1}",
     "la variante de llum más cercana: {1}"},
    {"page.details", "details (in English)", "detalls (en anglès)", "detalles (en inglés)"},
    {"page.probe-numbers", "mean difference {1}, max {2}, {3} of the pixels over",
     "diferència mitjana {1}, màxima {2}, {3} dels píxels per sobre",
     "diferencia media {1}, máxima {2}, {3} de los píxeles por encima"},
    {"probe.pass", "pass", "passa", "pasa"},
    {"probe.fail", "FAIL", "falla", "falla"},
    {"probe.timeout", "TIMEOUT", "temps excedit", "tiempo excedido"},
    {"probe.crashed", "CRASHED", "ha fallat el controlador", "ha fallado el controlador"},
    {"probe.skipped", "skipped", "no executada", "no ejecutada"},
    {"probe.inconclusive", "inconclusive", "no concloent", "no concluyente"},
    // What each probe shows (the student's page).
    {"purpose.plain", "a wrong formula (the plain case)", "una fórmula incorrecta (el cas simple)",
     "una fórmula incorrecta (el caso simple)"},
    {"purpose.close-light", "per vertex or per fragment (a big quad, a close light)",
     "per vèrtex o per fragment (un quadrat gran, un focus a prop)",
     "por vértice o por fragmento (un cuadrado grande, un foco cerca)"},
    {"purpose.moving-camera",
     "the light not multiplied by view (the camera moves, the light stays)",
     "el focus no multiplicat per view (la càmera es mou, el focus no)",
     "el foco no multiplicado por view (la cámara se mueve, el foco no)"},
    {"purpose.non-uniform-scale", "normals by mat3(view * TG) instead of the NormalMatrix",
     "normals per mat3(view * TG) en lloc de la NormalMatrix",
     "normales por mat3(view * TG) en lugar de la NormalMatrix"},
    {"purpose.light-behind", "specular without the N.L > 0 gate (a backlit sphere)",
     "especular sense la condició N.L > 0 (una esfera il·luminada per darrere)",
     "especular sin la condición N.L > 0 (una esfera iluminada por detrás)"},
    {"purpose.two-lights", "the ambient term added once per light",
     "el terme ambient sumat un cop per focus", "el término ambiente sumado una vez por foco"},
    {"purpose.grazing", "the normal not normalised again in the FS (a coarse, oblique sphere)",
     "la normal no normalitzada de nou al FS (una esfera basta, de biaix)",
     "la normal no normalizada de nuevo en el FS (una esfera basta, oblicua)"},
    {"purpose.shininess-0", "pow misuse: shininess 0 means no highlight",
     "mal ús de pow: brillantor 0 vol dir sense reflex",
     "mal uso de pow: brillo 0 significa sin reflejo"},
    {"purpose.shininess-high", "pow misuse: a large shininess, a tight highlight",
     "mal ús de pow: una brillantor gran, un reflex petit",
     "mal uso de pow: un brillo grande, un reflejo pequeño"},
    // The similar submissions (report.html's section).
    {"similar.title", "Similar submissions", "Trameses semblants", "Entregas parecidas"},
    {"similar.hint",
     "Pairs whose shaders share long runs of code once names, numbers and spacing are set aside "
     "(the skeleton's code and code most of the class shares not counted); byte-identical pairs "
     "always.",
     "Parells de trameses els shaders de les quals comparteixen trossos llargs de codi un cop "
     "deixats de banda els noms, els números i els espais (sense comptar el codi de l'esquelet "
     "ni el que comparteix la majoria de la classe); els parells idèntics byte a byte, sempre.",
     "Pares de entregas cuyos shaders comparten tramos largos de código una vez dejados de lado "
     "los nombres, los números y los espacios (sin contar el código del esqueleto ni el que "
     "comparte la mayoría de la clase); los pares idénticos byte a byte, siempre."},
    {"similar.none", "None.", "Cap.", "Ninguno."},
    {"similar.identical", "these two are byte-identical",
     "aquestes dues són idèntiques byte a byte", "estas dos son idénticas byte a byte"},
    {"similar.share", "these two share {1} of their code",
     "aquestes dues comparteixen el {1} del seu codi", "estas dos comparten el {1} de su código"},
    {"similar.lines", "lines {1}", "línies {1}", "líneas {1}"},
    {"similar.regions", "the matching code, side by side",
     "el codi coincident, l'un al costat de l'altre",
     "el código coincidente, uno al lado del otro"},
    // ---- end of report2's block ----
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
