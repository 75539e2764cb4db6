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

// The lab's words: the viewer's panel, labels, inspector and status lines (`llum view
// --lang`), and the page's (web/site, which reads this table through the wasm module). Kept
// apart from CATALOGUE above so that either grows without touching the other.
const Entry LAB_WORDS[] = {
    // Names of the scene format's values, as the panel and the page show them.
    {"name.none", "none", "cap", "ninguno"},
    {"name.world", "world (SCA)", "món (SCA)", "mundo (SCA)"},
    {"name.eye", "eye (SCO)", "ull (SCO)", "ojo (SCO)"},
    {"name.vertex", "vertex", "vèrtex", "vértice"},
    {"name.face", "face", "cara", "cara"},
    {"name.file", "file", "fitxer", "archivo"},
    // Shared by the viewer and the page.
    {"lab.your-shaders", "Your shaders", "Els teus shaders", "Tus shaders"},
    {"lab.shading", "Shading", "Ombrejat", "Sombreado"},
    {"lab.specular", "specular", "especular", "especular"},
    {"lab.perspective", "perspective", "perspectiva", "perspectiva"},
    {"lab.orthographic", "orthographic", "ortogràfica", "ortográfica"},
    {"lab.background", "background", "fons", "fondo"},
    {"lab.split-view", "Split view", "Vista dividida", "Vista dividida"},
    {"lab.split", "split", "divideix", "dividir"},
    {"lab.heat-map", "difference heat map", "mapa de calor de la diferència",
     "mapa de calor de la diferencia"},
    {"lab.heat-max", "heat map: largest difference {1}/255",
     "mapa de calor: diferència màxima {1}/255", "mapa de calor: diferencia máxima {1}/255"},
    {"lab.left", "left", "esquerra", "izquierda"},
    {"lab.right", "right", "dreta", "derecha"},
    {"lab.lights", "Lights", "Focus", "Focos"},
    {"lab.light", "light {1}", "focus {1}", "foco {1}"},
    {"lab.light-word", "light", "focus", "foco"},
    {"lab.directional", "directional", "direccional", "direccional"},
    {"lab.position", "position", "posició", "posición"},
    {"lab.direction", "direction", "direcció", "dirección"},
    {"lab.colour", "colour If", "color If", "color If"},
    {"lab.object", "object", "objecte", "objeto"},
    {"lab.object-section", "Object", "Objecte", "Objeto"},
    {"lab.material", "Material", "Material", "Material"},
    {"lab.normals", "normals", "normals", "normales"},
    {"lab.normals-section", "Normals", "Normals", "Normales"},
    {"lab.weighting", "weighting", "ponderació", "ponderación"},
    {"lab.weight.uniform", "uniform (lecture)", "uniforme (teoria)", "uniforme (teoría)"},
    {"lab.weight.area", "area", "àrea", "área"},
    {"lab.weight.angle", "angle", "angle", "ángulo"},
    // A primitive's parameters (the scene format's names).
    {"param.subdivisions", "subdivisions", "subdivisions", "subdivisiones"},
    {"param.slices", "slices", "talls", "cortes"},
    {"param.stacks", "stacks", "pisos", "pisos"},
    {"param.rings", "rings", "anells", "anillos"},
    {"param.sides", "sides", "costats", "lados"},
    {"param.tessellation", "tessellation", "teselació", "teselación"},
    {"lab.explain", "Explain", "Explicació", "Explicación"},
    {"lab.click-pixel", "Click a pixel of the picture.", "Fes clic en un píxel de la imatge.",
     "Haz clic en un píxel de la imagen."},
    // A split view's label (the screenshot's and the window's).
    {"label.difference", "difference |left - right|", "diferència |esquerra - dreta|",
     "diferencia |izquierda - derecha|"},
    {"label.yours", "yours, {1}", "el teu, {1}", "el tuyo, {1}"},
    {"label.yours-watch", "yours, watch {1}", "el teu, observant {1}", "el tuyo, observando {1}"},
    {"label.no-shaders", "no shaders open", "cap shader obert", "ningún shader abierto"},
    {"label.your-stage", "your stage", "la teva etapa", "tu etapa"},
    {"label.yours-is", "yours is {1}", "el teu és {1}", "el tuyo es {1}"},
    {"label.normals.vertex", "vertex normals", "normals per vèrtex", "normales por vértice"},
    {"label.normals.face", "face normals", "normals per cara", "normales por cara"},
    {"label.normals.file", "file normals", "normals del fitxer", "normales del archivo"},
    {"label.normals.mixed", "mixed normals", "normals mixtes", "normales mixtas"},
    {"label.face-lit", "lit with face normals", "il·luminat amb les normals de les cares",
     "iluminado con las normales de las caras"},
    // The viewer's panel.
    {"view.summary", "{1} triangles, view {2}x{3}", "{1} triangles, vista {2}x{3}",
     "{1} triángulos, vista {2}x{3}"},
    {"view.shading-and-view", "Shading and view", "Ombrejat i vista", "Sombreado y vista"},
    {"view.provoking", "provoking vertex", "vèrtex provocador", "vértice provocador"},
    {"view.last", "last", "l'últim", "el último"},
    {"view.first", "first", "el primer", "el primero"},
    {"view.two-sided", "two-sided lighting", "il·luminació per les dues cares",
     "iluminación por las dos caras"},
    {"view.cull", "cull back faces (extension)", "elimina les cares del darrere (extensió)",
     "elimina las caras traseras (extensión)"},
    {"view.left-yours", "left: yours", "esquerra: el teu", "izquierda: el tuyo"},
    {"view.right-yours", "right: yours", "dreta: el teu", "derecha: el tuyo"},
    {"view.overlays", "overlays", "superposicions", "superposiciones"},
    {"view.wireframe", "wireframe", "filferro", "alambre"},
    {"view.light-markers", "light markers", "marques dels focus", "marcas de los focos"},
    {"view.vertex-normals", "vertex normals", "normals dels vèrtexs", "normales de los vértices"},
    {"view.face-normals", "face normals", "normals de les cares", "normales de las caras"},
    {"view.normal-length", "normal length x", "llargada de les normals x",
     "longitud de las normales x"},
    {"view.ambient", "ambient Ia", "ambient Ia", "ambiente Ia"},
    {"view.attach", "attach to camera", "lliga'l a la càmera", "vincúlalo a la cámara"},
    {"view.remove", "remove", "elimina", "eliminar"},
    {"view.add-light", "add a light", "afegeix un focus", "añadir un foco"},
    {"view.no-objects", "no objects", "cap objecte", "ningún objeto"},
    {"view.counts", "{1} triangles, {2} vertices", "{1} triangles, {2} vèrtexs",
     "{1} triángulos, {2} vértices"},
    {"view.file-materials", "(the file's materials; editing sets one for the object)",
     "(els materials del fitxer; editar-lo en fixa un per a l'objecte)",
     "(los materiales del archivo; editarlo fija uno para el objeto)"},
    {"view.click-hint", "click a pixel in the view: what the pipeline computes there",
     "fes clic en un píxel de la vista: què hi calcula el pipeline",
     "haz clic en un píxel de la vista: qué calcula allí el pipeline"},
    {"view.files", "Files", "Fitxers", "Archivos"},
    {"view.open", "open", "obre", "abrir"},
    {"view.save", "save scene", "desa l'escena", "guardar la escena"},
    {"view.screenshot", "screenshot", "captura", "captura"},
    {"view.drop-hint", "or drop a model or scene on the window",
     "o deixa anar un model o una escena a la finestra",
     "o suelta un modelo o una escena en la ventana"},
    {"view.vertex-shader", "vertex", "vèrtexs", "vértices"},
    {"view.fragment-shader", "fragment", "fragments", "fragmentos"},
    {"view.open-pair", "open pair", "obre el parell", "abrir el par"},
    {"view.reload", "reload", "torna a carregar", "recargar"},
    {"view.no-pair", "no shaders open: llum view --shaders A.vert B.frag",
     "cap shader obert: llum view --shaders A.vert B.frag",
     "ningún shader abierto: llum view --shaders A.vert B.frag"},
    {"view.watch", "watch", "observa", "observar"},
    {"view.off", "off", "treu", "quitar"},
    {"view.watching", "watching {1}...", "observant {1}...", "observando {1}..."},
    {"view.check-running", "llum check: running in the background...",
     "llum check: s'executa en segon pla...", "llum check: se ejecuta en segundo plano..."},
    {"view.check-result", "llum check: {1} ({2} s)", "llum check: {1} ({2} s)",
     "llum check: {1} ({2} s)"},
    {"view.older", ", of an older version", ", d'una versió anterior", ", de una versión anterior"},
    {"view.fixed-light",
     "your shader fixes the light: the reference is lit by the {1} llum check read back, {2} in "
     "{3}",
     "el teu shader fixa el focus: la referència s'il·lumina amb la {1} que llum check n'ha "
     "llegit, {2} en {3}",
     "tu shader fija el foco: la referencia se ilumina con la {1} que llum check ha leído, {2} "
     "en {3}"},
    {"view.stage-vertex", "your program lights per vertex: the reference beside it is gouraud",
     "el teu programa il·lumina per vèrtex: la referència del costat és gouraud",
     "tu programa ilumina por vértice: la referencia de al lado es gouraud"},
    {"view.stage-fragment", "your program lights per fragment: the reference beside it is phong",
     "el teu programa il·lumina per fragment: la referència del costat és phong",
     "tu programa ilumina por fragmento: la referencia de al lado es phong"},
    {"view.show-probe", "show probe {1}", "mostra la prova {1}", "mostrar la prueba {1}"},
    {"view.inspector", "Pixel inspector", "Inspector de píxels", "Inspector de píxeles"},
    {"view.inspected", "pixel ({1}, {2}) of view {3}: llum explain",
     "píxel ({1}, {2}) de la vista {3}: llum explain",
     "píxel ({1}, {2}) de la vista {3}: llum explain"},
    {"view.tracing", "yours: tracing your program at this pixel...",
     "el teu: seguint el teu programa en aquest píxel...",
     "el tuyo: siguiendo tu programa en este píxel..."},
    {"view.yours-not-drawn", "yours: not drawn yet at this size",
     "el teu: encara no dibuixat a aquesta mida", "el tuyo: aún no dibujado a este tamaño"},
    {"view.yours-colour", "yours (the student's program): {1}", "el teu (el teu programa): {1}",
     "el tuyo (tu programa): {1}"},
    {"view.reference-colour", "reference ({1}, explained below): {2}",
     "referència ({1}, explicada a sota): {2}", "referencia ({1}, explicada debajo): {2}"},
    {"view.difference-colour", "difference yours - reference: {1}",
     "diferència el teu - referència: {1}", "diferencia el tuyo - referencia: {1}"},
    {"view.heat-not-pipeline",
     "the heat map view shows a difference, not a pipeline: click the left or right view",
     "la vista del mapa de calor mostra una diferència, no un pipeline: fes clic a la vista "
     "esquerra o dreta",
     "la vista del mapa de calor muestra una diferencia, no un pipeline: haz clic en la vista "
     "izquierda o derecha"},
    {"view.at-pixel", "{1} at the pixel {2}", "{1} al píxel {2}", "{1} en el píxel {2}"},
    {"view.towards", "(towards you)", "(cap a tu)", "(hacia ti)"},
    {"view.away", "(away from you)", "(lluny de tu)", "(alejándose de ti)"},
    {"view.vertex-n", "vertex {1}", "vèrtex {1}", "vértice {1}"},
    {"view.diffuse", "diffuse", "difús", "difuso"},
    {"view.ambient-term", "ambient", "ambient", "ambiente"},
    {"label.left-out-1", "1 label left out (no room in this view)",
     "1 etiqueta deixada fora (no hi cap en aquesta vista)",
     "1 etiqueta dejada fuera (no cabe en esta vista)"},
    {"label.left-out", "{1} labels left out (no room in this view)",
     "{1} etiquetes deixades fora (no hi caben en aquesta vista)",
     "{1} etiquetas dejadas fuera (no caben en esta vista)"},
    {"view.departure", "the first departure:", "la primera desviació:", "la primera desviación:"},
    {"view.corner", "{1} triangles  {2}", "{1} triangles  {2}", "{1} triángulos  {2}"},
    {"view.corner-fps", "{1} fps  {2} triangles  {3}", "{1} fps  {2} triangles  {3}",
     "{1} fps  {2} triángulos  {3}"},
    {"view.opened", "opened {1}", "s'ha obert {1}", "se ha abierto {1}"},
    {"view.saved", "saved {1}", "s'ha desat {1}", "se ha guardado {1}"},
    {"view.wrote", "wrote {1}", "s'ha escrit {1}", "se ha escrito {1}"},
    {"view.probe", "llum check's probe {1}", "la prova {1} de llum check",
     "la prueba {1} de llum check"},
    // The keys (H).
    {"view.keys", "keys", "tecles", "teclas"},
    {"key.left-drag", "left drag", "arrossegar amb l'esquerre", "arrastrar con el izquierdo"},
    {"key.left-drag.does", "orbit (on a light marker: move the light)",
     "orbita (sobre la marca d'un focus: mou el focus)",
     "orbita (sobre la marca de un foco: mueve el foco)"},
    {"key.middle-drag", "middle drag, shift + left drag",
     "arrossegar amb el del mig, majúscules + esquerre",
     "arrastrar con el central, mayúsculas + izquierdo"},
    {"key.middle-drag.does", "pan", "desplaça", "desplaza"},
    {"key.wheel", "wheel", "roda", "rueda"},
    {"key.wheel.does", "zoom", "apropa / allunya", "acerca / aleja"},
    {"key.click", "click", "clic", "clic"},
    {"key.click.does", "pick a pixel for the inspector", "tria un píxel per a l'inspector",
     "elige un píxel para el inspector"},
    {"key.shading.does", "shading none / flat / gouraud / phong",
     "ombrejat cap / flat / gouraud / phong", "sombreado ninguno / flat / gouraud / phong"},
    {"key.reset.does", "reset the camera", "restableix la càmera", "restablece la cámara"},
    {"key.frame.does", "frame the scene", "enquadra l'escena", "encuadra la escena"},
    {"key.projection.does", "perspective / orthographic", "perspectiva / ortogràfica",
     "perspectiva / ortográfica"},
    {"key.split.does", "split view on / off", "vista dividida sí / no", "vista dividida sí / no"},
    {"key.heat.does", "difference heat map on / off", "mapa de calor de la diferència sí / no",
     "mapa de calor de la diferencia sí / no"},
    {"key.wireframe.does", "wireframe", "filferro", "alambre"},
    {"key.normals.does", "vertex normals", "normals dels vèrtexs", "normales de los vértices"},
    {"key.markers.does", "light markers", "marques dels focus", "marcas de los focos"},
    {"key.screenshot.does", "screenshot of the 3D view (PNG)", "captura de la vista 3D (PNG)",
     "captura de la vista 3D (PNG)"},
    {"key.help.does", "this help", "aquesta ajuda", "esta ayuda"},
    {"key.quit.does", "quit", "surt", "salir"},
    // The page (web/site).
    {"web.title", "llum: the lighting lab", "llum: el laboratori d'il·luminació",
     "llum: el laboratorio de iluminación"},
    {"web.intro",
     "The lighting lab: llum's own C++ compiled to WebAssembly, drawing with llum's OpenGL "
     "renderer on WebGL2 or with the CPU reference (exactly what llum render --backend cpu "
     "computes). Click the picture to explain a pixel.",
     "El laboratori d'il·luminació: el C++ de llum compilat a WebAssembly, que dibuixa amb el "
     "renderer OpenGL de llum sobre WebGL2 o amb la referència de CPU (exactament el que calcula "
     "llum render --backend cpu). Fes clic a la imatge per explicar-ne un píxel.",
     "El laboratorio de iluminación: el C++ de llum compilado a WebAssembly, que dibuja con el "
     "renderer OpenGL de llum sobre WebGL2 o con la referencia de CPU (exactamente lo que calcula "
     "llum render --backend cpu). Haz clic en la imagen para explicar un píxel."},
    {"web.language", "language", "llengua", "idioma"},
    {"web.your-shaders-on", "your shaders", "els teus shaders", "tus shaders"},
    {"web.reference", "reference", "referència", "referencia"},
    {"web.reference.auto", "your program's stage (as llum check reads it)",
     "l'etapa del teu programa (com la llegeix llum check)",
     "la etapa de tu programa (como la lee llum check)"},
    {"web.reference.gouraud", "gouraud (per vertex)", "gouraud (per vèrtex)",
     "gouraud (por vértice)"},
    {"web.reference.phong", "phong (per fragment)", "phong (per fragment)",
     "phong (por fragmento)"},
    {"web.scene-section", "Scene", "Escena", "Escena"},
    {"web.scene", "scene", "escena", "escena"},
    {"web.open", "open", "obre", "abrir"},
    {"web.size", "size", "mida", "tamaño"},
    {"web.renderer", "renderer", "renderer", "renderer"},
    {"web.renderer.cpu", "CPU reference", "referència de CPU", "referencia de CPU"},
    {"web.light-section", "Light", "Focus", "Foco"},
    {"web.drag-light", "a drag moves the light", "arrossegar mou el focus",
     "arrastrar mueve el foco"},
    {"web.vertex-shader", "vertex shader", "vertex shader", "vertex shader"},
    {"web.fragment-shader", "fragment shader", "fragment shader", "fragment shader"},
    {"web.compile", "compile and draw", "compila i dibuixa", "compilar y dibujar"},
    {"web.start-again", "start again", "torna a començar", "empezar de nuevo"},
    {"web.loading", "loading...", "carregant...", "cargando..."},
    {"web.each-view", " each view", " cada vista", " cada vista"},
    {"web.drawn", "{1}{2}, {3}: drawn in {4} ms by the {5}",
     "{1}{2}, {3}: dibuixat en {4} ms per la {5}", "{1}{2}, {3}: dibujado en {4} ms por la {5}"},
    {"web.by.gpu", "GPU (WebGL2)", "GPU (WebGL2)", "GPU (WebGL2)"},
    {"web.by.cpu", "CPU reference", "referència de CPU", "referencia de CPU"},
};

const Entry* find(std::string_view id) {
    for (const Entry& e : CATALOGUE)
        if (id == e.id)
            return &e;
    for (const Entry& e : LAB_WORDS)
        if (id == e.id)
            return &e;
    return nullptr;
}

const char* inLanguage(const Entry& e, Language language) {
    return language == Language::Catalan ? e.ca : language == Language::Spanish ? e.es : e.en;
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
    std::string text = inLanguage(*e, language);
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string key = "{" + std::to_string(i + 1) + "}";
        for (std::size_t at = text.find(key); at != std::string::npos;
             at = text.find(key, at + args[i].size()))
            text.replace(at, key.size(), args[i]);
    }
    return text;
}

const char* messageText(std::string_view id, Language language) {
    const Entry* e = find(id);
    if (!e)
        throw std::out_of_range("no message \"" + std::string(id) + "\" in llum's catalogue");
    return inLanguage(*e, language);
}

std::vector<std::string> messageIds() {
    std::vector<std::string> ids;
    for (const Entry& e : CATALOGUE)
        ids.push_back(e.id);
    for (const Entry& e : LAB_WORDS)
        ids.push_back(e.id);
    return ids;
}

} // namespace llum
