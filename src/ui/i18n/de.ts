/**
 * German: the page's words (translate.ts explains the catalogue; its keys are the English texts).
 * Another language is a copy of this file with its values translated.
 */
import type { Catalogue } from '../translate.ts';

const de: Catalogue = {
  lang: 'de',
  strings: {
    // The top bar and the transport
    'Spacetime Control': 'Spacetime Control',
    Play: 'Abspielen',
    Pause: 'Pause',
    Step: 'Schritt',
    Reset: 'Zurücksetzen',
    'Speed set': 'Tempo',
    Settings: 'Einstellungen',
    Landscape: 'Landschaft',
    Lesson: 'Lektion',
    'Lecture tour': 'Vorlesungstour',
    Present: 'Präsentieren',
    // Short on purpose: on a projector at 1024 px the chart's three buttons share the x title's row.
    'True proportions': 'Maßstabstreu',
    'High-contrast colours': 'Kontrastreiche Farben',
    'High-contrast colours: for a projector and colour-blind viewers (key C; kept in the link)':
      'Kontrastreiche Farben: für Beamer und farbenblinde Zuschauer (Taste C; im Link gespeichert)',
    'Discontinuity lab': 'Unstetigkeitslabor',
    'Save PNG': 'PNG speichern',
    'Save SVG': 'SVG speichern',
    History: 'Verlauf',
    Live: 'Live',
    Close: 'Schließen',
    'Optimization controls': 'Steuerung der Optimierung',
    'Play the optimization; a stopped run runs on from where it stopped (Space or P)':
      'Optimierung abspielen; ein angehaltener Lauf geht dort weiter, wo er stand (Leertaste oder P)',
    'Step: exactly one iteration, then pause (S or →)':
      'Schritt: genau eine Iteration, dann Pause (S oder →)',
    // An accessible name holds the visible words (axe's label-content-name-mismatch).
    'Reset to the initial guess, iteration 0 (R)': 'Zurücksetzen auf die Anfangsschätzung, Iteration 0 (R)',
    'Settings, keyframes and convergence (a drawer over the page)':
      'Einstellungen, Keyframes und Konvergenz (eine Schublade über der Seite)',
    "Landscape: show the loss landscape in the chart's place (press again for the arc)":
      'Landschaft: die Verlustlandschaft an der Stelle des Diagramms zeigen (noch einmal: die Bahn)',
    "Lesson: show the lecture's steps with live maths in the table's place (press again for the table)":
      'Lektion: die Schritte der Vorlesung mit laufender Mathematik an der Stelle der Tabelle (noch einmal: die Tabelle)',
    'Lecture tour: the lecture stop by stop, from a clicker (PageDown / PageUp), in presentation mode':
      'Vorlesungstour: die Vorlesung Station für Station, mit einem Presenter (Bild ab / Bild auf), im Präsentationsmodus',
    'Present (F): chart, numbers and table on one screen in large type':
      'Präsentieren (F): Diagramm, Zahlen und Tabelle auf einem Bildschirm in großer Schrift',
    'Load the last good scenario and start the solver again':
      'Das letzte gültige Szenario laden und den Löser neu starten',
    'Use the suggested step size and start again': 'Die vorgeschlagene Schrittweite nehmen und neu beginnen',
    'True proportions: the same scale on both axes (off: each axis fits the arc)':
      'Maßstabstreu: derselbe Maßstab auf beiden Achsen (aus: jede Achse passt sich der Bahn an)',
    'Discontinuity lab: φ along a line through the current iterate with three slopes and the contact changes':
      'Unstetigkeitslabor: φ entlang einer Geraden durch die aktuelle Iterierte, mit drei Steigungen und den Kontaktwechseln',
    'Save PNG: the trajectory chart as an image at 2× its size on screen (for slides)':
      'PNG speichern: das Bahndiagramm als Bild in doppelter Bildschirmgröße (für Folien)',
    'Save SVG: the trajectory chart as a vector image': 'SVG speichern: das Bahndiagramm als Vektorgrafik',
    'Save PNG: the convergence chart as an image at 2× its size on screen (for slides)':
      'PNG speichern: das Konvergenzdiagramm als Bild in doppelter Bildschirmgröße (für Folien)',
    'Save SVG: the convergence chart as a vector image':
      'SVG speichern: das Konvergenzdiagramm als Vektorgrafik',
    'History of this run': 'Verlauf dieses Laufs',
    'Live: back to the running optimization (Escape)': 'Live: zurück zur laufenden Optimierung (Esc)',
    Legend: 'Legende',
    Trajectory: 'Bahn',

    // The chart's legend and loading states
    'current arc (a dot per timestep)': 'aktuelle Bahn (ein Punkt je Zeitschritt)',
    'earlier iterations': 'frühere Iterationen',
    'target at step k (drag it)': 'Ziel bei Schritt k (ziehen)',
    'miss at step k': 'Abweichung bei Schritt k',
    'initial velocity v₀': 'Anfangsgeschwindigkeit v₀',
    'god forces aᵢ (per-step controls)': 'Gotteskräfte aᵢ (Steuerung je Schritt)',
    'pinned target (holds)': 'festgestecktes Ziel (bleibt)',
    // The saved figure's legend (mainChart.ts legendEntry; a scene's solids by Scene.legend)
    'earlier iterations (it. n at their ends)': 'frühere Iterationen (It. n an ihren Enden)',
    'target at step k (square: pinned)': 'Ziel bei Schritt k (Quadrat: festgesteckt)',
    'predicted arc (first order in Δu)': 'vorhergesagte Bahn (erste Ordnung in Δu)',
    'start (step 0)': 'Start (Schritt 0)',
    bounce: 'Aufprall',
    'chain at the slider’s timestep': 'Kette beim Zeitschritt des Schiebereglers',
    'chain at other timesteps': 'Kette bei anderen Zeitschritten',
    surfaces: 'Flächen',
    floor: 'Boden',
    walls: 'Wände',
    'left wall': 'linke Wand',
    'right wall': 'rechte Wand',
    ledge: 'Sims',
    'Loading the lesson…': 'Die Lektion wird geladen…',
    'Loading the loss landscape…': 'Die Verlustlandschaft wird geladen…',
    'Loading the keyframe panel…': 'Die Keyframe-Tafel wird geladen…',
    'Loading the stability gauge…': 'Die Stabilitätsanzeige wird geladen…',
    'Loading the sensitivity table…': 'Die Sensitivitätstabelle wird geladen…',

    // Cards
    'Controls and keyframes': 'Steuergrößen und Keyframes',
    'what the optimizer may change, and the goals': 'was der Optimierer ändern darf, und die Ziele',
    Convergence: 'Konvergenz',
    'objective and gradient norm per iteration of this run (since the last drag or edit)':
      'Zielfunktion und Gradientennorm je Iteration dieses Laufs (seit dem letzten Ziehen oder Ändern)',
    'All runs since the page was opened': 'Alle Läufe seit dem Öffnen der Seite',
    'Show every run since the page was opened, with a dotted line where each run began':
      'Jeden Lauf seit dem Öffnen der Seite zeigen, mit einer gepunkteten Linie an jedem Laufbeginn',
    'All runs since the page was opened: every run, a dotted line where each began':
      'Alle Läufe seit dem Öffnen der Seite: jeder Lauf, eine gepunktete Linie an jedem Beginn',
    'Current iterate': 'Aktuelle Iterierte',
    Iteration: 'Iteration',
    '(of this run)': '(dieses Laufs)',
    'Objective φ': 'Zielfunktion φ',
    'Controls u = v₀': 'Steuergrößen u = v₀',
    'Gradient dφ/du': 'Gradient dφ/du',
    Bounces: 'Aufpraller',
    Status: 'Status',
    'Paused: press Step or Play': 'Angehalten: Schritt oder Abspielen drücken',
    Undo: 'Rückgängig',
    Redo: 'Wiederholen',
    'Reset all': 'Alles zurücksetzen',
    'Undo and reset': 'Rückgängig und zurücksetzen',
    'Undo the last drag or edit (Ctrl+Z)': 'Das letzte Ziehen oder Ändern rückgängig machen (Strg+Z)',
    'Undo the last drag or edit': 'Das letzte Ziehen oder Ändern rückgängig machen',
    'Redo what was undone (Ctrl+Shift+Z or Ctrl+Y)':
      'Rückgängig Gemachtes wiederholen (Strg+Umschalt+Z oder Strg+Y)',
    'Redo what was undone': 'Rückgängig Gemachtes wiederholen',
    'Return every setting, target and keyframe to the current preset (undoable)':
      'Jede Einstellung, jedes Ziel und jeden Keyframe auf die aktuelle Vorlage zurücksetzen (rückgängig machbar)',
    'Reset all settings to the current preset':
      'Alles zurücksetzen: alle Einstellungen auf die aktuelle Vorlage',

    // Settings
    System: 'System',
    'Point mass': 'Massenpunkt',
    'Bouncing ball': 'Springender Ball',
    Rope: 'Seil',
    Preset: 'Vorlage',
    'Lecture example': 'Beispiel der Vorlesung',
    'Lecture, step 0.02 (above the stability limit 1/81)':
      'Vorlesung, Schrittweite 0,02 (über der Stabilitätsgrenze 1/81)',
    'Air drag and head wind': 'Luftwiderstand und Gegenwind',
    'God forces through three keyframes': 'Gotteskräfte durch drei Keyframes',
    'Two keyframes that disagree (compromise)': 'Zwei Keyframes, die sich widersprechen (Kompromiss)',
    'Custom (edited or from a link)': 'Eigene (geändert oder aus einem Link)',
    'The physical system simulated: switching opens its first preset (undoable)':
      'Das simulierte physikalische System: ein Wechsel öffnet seine erste Vorlage (rückgängig machbar)',
    Simulation: 'Simulation',
    'Steps N': 'Schritte N',
    'Target step k': 'Zielschritt k',
    'Timestep dt': 'Zeitschritt dt',
    'Initial guess vx': 'Anfangsschätzung vx',
    'Initial guess vy': 'Anfangsschätzung vy',
    'Physics: point mass': 'Physik: Massenpunkt',
    'Physics: bouncing ball': 'Physik: springender Ball',
    'Physics: rope': 'Physik: Seil',
    'Gravity g': 'Schwerkraft g',
    'Drag c': 'Widerstand c',
    'Wind wx': 'Wind wx',
    'Wind wy': 'Wind wy',
    'Optimizer and gradient': 'Optimierer und Gradient',
    Optimizer: 'Optimierer',
    'Fixed-step GD': 'GD mit fester Schrittweite',
    'GD + line search': 'GD + Liniensuche',
    'Momentum (Nesterov)': 'Momentum (Nesterov)',
    Adam: 'Adam',
    'Gauss–Newton / LM': 'Gauß–Newton / LM',
    'L-BFGS (quasi-Newton)': 'L-BFGS (Quasi-Newton)',
    'GD step size': 'GD-Schrittweite',
    'Initial trial step': 'Erste Probeschrittweite',
    'Step size (learning rate)': 'Schrittweite (Lernrate)',
    'Momentum β': 'Momentum β',
    'Max iterations': 'Höchstzahl Iterationen',
    Gradient: 'Gradient',
    auto: 'automatisch',
    'forward sensitivities': 'Vorwärtssensitivitäten',
    adjoint: 'adjungiert',
    'finite differences': 'finite Differenzen',
    Target: 'Ziel',
    'Target x': 'Ziel x',
    'Target y': 'Ziel y',
    'Copy link': 'Link kopieren',
    'Export scenario': 'Szenario exportieren',
    'Import…': 'Importieren…',
    'Embed…': 'Einbetten…',
    'Number of timesteps: the trajectory has states x₀ … x_N':
      'Anzahl der Zeitschritte: die Bahn hat die Zustände x₀ … x_N',
    'The timestep at which the arc must reach the target':
      'Der Zeitschritt, bei dem die Bahn das Ziel erreichen muss',
    'Length of one explicit Euler step': 'Länge eines expliziten Euler-Schritts',
    'Initial x velocity the optimization starts from (control c1)':
      'x-Anfangsgeschwindigkeit, von der die Optimierung ausgeht (Steuergröße c1)',
    'Initial y velocity the optimization starts from (control c2)':
      'y-Anfangsgeschwindigkeit, von der die Optimierung ausgeht (Steuergröße c2)',
    'How the controls are updated from the gradient':
      'Wie die Steuergrößen aus dem Gradienten aktualisiert werden',
    'Gradient-descent step: u ← u − step · dφ/du (the lecture uses 0.01)':
      'Gradientenabstieg: u ← u − Schrittweite · dφ/du (die Vorlesung nimmt 0,01)',
    'Nesterov momentum: the share of the last step carried into the next (0 = plain GD)':
      'Nesterov-Momentum: der Anteil des letzten Schritts, der in den nächsten eingeht (0 = einfacher GD)',
    'The run stops after this many iterations (iteration limit)':
      'Der Lauf endet nach so vielen Iterationen (Iterationsgrenze)',
    'How dφ/du is computed; auto picks the adjoint when the controls outnumber the objective terms':
      'Wie dφ/du berechnet wird; automatisch wählt die adjungierte Methode, wenn es mehr Steuergrößen als Zielterme gibt',
    'Where the arc must be at step k (drag the target or use the arrow keys)':
      'Wo die Bahn bei Schritt k sein muss (das Ziel ziehen oder die Pfeiltasten nehmen)',
    'Copy link: an address that opens this scenario':
      'Link kopieren: eine Adresse, die dieses Szenario öffnet',
    'Export scenario: download it as a JSON file (the CLI reads it with --scenario)':
      'Szenario exportieren: als JSON-Datei herunterladen (die CLI liest sie mit --scenario)',
    'Import… a scenario JSON file': 'Importieren… einer Szenario-JSON-Datei',
    'Embed…: an iframe snippet of this scenario for a slide or a web page':
      'Einbetten…: ein iframe-Schnipsel dieses Szenarios für eine Folie oder eine Webseite',
    'Close the settings drawer (Esc)': 'Die Einstellungsschublade schließen (Esc)',

    // Keyboard shortcuts
    Keyboard: 'Tastatur',
    'Keyboard shortcuts': 'Tastenkürzel',
    Space: 'Leertaste',
    or: 'oder',
    'play / pause': 'abspielen / anhalten',
    'high-contrast colours (projector, colour-blind safe) on / off':
      'kontrastreiche Farben (Beamer, für Farbenblinde) an / aus',
    'one step (exactly one iteration)': 'ein Schritt (genau eine Iteration)',
    'reset to the initial guess': 'zurück zur Anfangsschätzung',
    slower: 'langsamer',
    faster: 'schneller',
    'focus the target (then arrows move it)': 'das Ziel fokussieren (dann bewegen es die Pfeile)',
    undo: 'rückgängig',
    redo: 'wiederholen',
    'leave the history scrubber (back to live)': 'den Verlauf verlassen (zurück zu live)',
    'On the focused target:': 'Auf dem fokussierten Ziel:',
    'On a focused target:': 'Auf einem fokussierten Ziel:',
    'pin / unpin,': 'feststecken / lösen,',
    remove: 'entfernen',
    'Press on the arc and drag: a new keyframe at that step':
      'Auf die Bahn drücken und ziehen: ein neuer Keyframe bei diesem Schritt',
    'next / previous lesson step': 'nächster / voriger Lektionsschritt',

    // The sensitivity table
    'Sensitivity table': 'Sensitivitätstabelle',
    'the lecture’s layout, live': 'im Aufbau der Vorlesung, live',
    'Copy Markdown': 'Markdown kopieren',
    'Copy LaTeX': 'LaTeX kopieren',
    'Export CSV': 'CSV exportieren',
    'Copy Markdown: the table as shown': 'Markdown kopieren: die Tabelle wie gezeigt',
    'Copy LaTeX: the table as shown': 'LaTeX kopieren: die Tabelle wie gezeigt',
    "Export CSV: the current iterate's table": 'CSV exportieren: die Tabelle der aktuellen Iterierten',

    // The charts (axis titles, legends, hover labels) and the chart library's tool tips
    'x (m)': 'x (m)',
    'objective φ': 'Zielfunktion φ',
    'gradient norm |∇φ|': 'Gradientennorm |∇φ|',
    'iteration of this run': 'Iteration dieses Laufs',
    'iteration since the page was opened': 'Iteration seit dem Öffnen der Seite',
    'log scale': 'log. Skala',
    'iteration %{x}<br>φ = %{y:.6g}<extra></extra>': 'Iteration %{x}<br>φ = %{y:.6g}<extra></extra>',
    'iteration %{x}<br>|∇φ| = %{y:.6g}<extra></extra>': 'Iteration %{x}<br>|∇φ| = %{y:.6g}<extra></extra>',
    'step %{customdata}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>':
      'Schritt %{customdata}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
    'start (step 0)<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>':
      'Start (Schritt 0)<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
    'target at %{text}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>':
      'Ziel bei %{text}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
    'predicted step %{customdata}<br>x = %{x:.6g} m<br>y = %{y:.6g} m<extra></extra>':
      'vorhergesagter Schritt %{customdata}<br>x = %{x:.6g} m<br>y = %{y:.6g} m<extra></extra>',
    // A named place of the bouncing ball's scene (sceneTraces.ts): the gap between the ledge and a wall
    cup: 'Becher',

    // Run-time words: status, readout, keyframes, notices, verdicts
    Paused: 'Angehalten',
    Running: 'Läuft',
    off: 'aus',
    'step k': 'Schritt k',
    'miss –': 'Abweichung –',
    'target velocity': 'Zielgeschwindigkeit',
    '+ Add keyframe': '+ Keyframe hinzufügen',
    Pin: 'Feststecken',
    Pinned: 'Festgesteckt',
    Remove: 'Entfernen',
    'Controls u': 'Steuergrößen u',
    'No effect: there are no force controls.': 'Ohne Wirkung: es gibt keine Kraft-Steuergrößen.',
    'Press on any point of the arc and drag to add a keyframe at that timestep. On a focused target: arrows move it, P pins it, Delete removes it.':
      'Auf einen Punkt der Bahn drücken und ziehen: ein Keyframe bei diesem Zeitschritt. Auf einem fokussierten Ziel: die Pfeile bewegen es, P steckt es fest, Entf entfernt es.',
    'Press on any particle of the chain (or of a ghost chain) and drag to add a keyframe on that particle at that timestep; or add one here and type its particle and step. On a focused target: arrows move it, P pins it, Delete removes it.':
      'Auf ein Teilchen der Kette (oder einer Geisterkette) drücken und ziehen: ein Keyframe auf diesem Teilchen bei diesem Zeitschritt; oder hier einen hinzufügen und Teilchen und Schritt eintippen. Auf einem fokussierten Ziel: die Pfeile bewegen es, P steckt es fest, Entf entfernt es.',
    'Between limit/2 and the limit: the iterates overshoot and oscillate, but converge.':
      'Zwischen Grenze/2 und der Grenze: die Iterierten schießen über und schwingen, konvergieren aber.',
    'Above the limit 2/λmax: each step overshoots by more than it corrects, and the iterates diverge.':
      'Über der Grenze 2/λmax: jeder Schritt schießt weiter über, als er korrigiert, und die Iterierten divergieren.',
    'Below limit/2: the iterates approach without overshooting.':
      'Unter Grenze/2: die Iterierten nähern sich, ohne überzuschießen.',
    'The line search halves a step that would not lower φ, so it cannot diverge: no limit to respect.':
      'Die Liniensuche halbiert einen Schritt, der φ nicht senken würde, und kann daher nicht divergieren: keine Grenze zu beachten.',
    'Gauss–Newton solves for its step (damped when needed): no step size, no limit.':
      'Gauß–Newton berechnet seinen Schritt selbst (gedämpft, wenn nötig): keine Schrittweite, keine Grenze.',
    'The stability limit is for fixed-step GD only':
      'Die Stabilitätsgrenze gilt nur für GD mit fester Schrittweite',
    'Step size (unused)': 'Schrittweite (unbenutzt)',
    'First trial step': 'Erste Probeschrittweite',
    'The optimum is a compromise:': 'Das Optimum ist ein Kompromiss:',
    'the effort weight λ costs more than the keyframe misses it would remove; lower it to hit the targets closer. Residual distances:':
      'das Aufwandsgewicht λ kostet mehr als die Abweichungen an den Keyframes, die es beseitigen würde; senken Sie es, um die Ziele genauer zu treffen. Verbleibende Abstände:',
    'pause or step to see it: at this problem size it is left out while the run plays':
      'anhalten oder einen Schritt machen, um sie zu sehen: bei dieser Problemgröße fehlt sie, solange der Lauf spielt',
    'Each column is a timestep. d': 'Jede Spalte ist ein Zeitschritt. d',
    state: 'Zustand',
    'move it (': 'bewegen es (',
    ': further)': ': weiter)',
    'presentation mode (': 'Präsentationsmodus (',
    "changes (in the lecture's mode c1, c2 are the initial x and y velocity; with god forces the pager names each control, e.g. a12x = the x force at step 12). Point at a column to find it on the arc.":
      'ändert (im Modus der Vorlesung sind c1, c2 die x- und y-Anfangsgeschwindigkeit; bei Gotteskräften nennt der Blätterer jede Steuergröße, z. B. a12x = die x-Kraft bei Schritt 12). Auf eine Spalte zeigen, um sie auf der Bahn zu finden.',
    'says how that state moves when control':
      'sagt, wie sich dieser Zustand bewegt, wenn sich die Steuergröße',
    'closes its settings drawer)': 'schließt die Einstellungsschublade)',
    'auto → adjoint': 'automatisch → adjungiert',
    'auto → forward sensitivities': 'automatisch → Vorwärtssensitivitäten',

    // The landscape and the measuring tools
    'φ over the two controls, contours on a log scale':
      'φ über den beiden Steuergrößen, Höhenlinien logarithmisch',
    'a 2-D slice of φ through the current iterate, contours on a log scale':
      'ein 2-D-Schnitt von φ durch die aktuelle Iterierte, Höhenlinien logarithmisch',
    'Computing the landscape…': 'Die Landschaft wird berechnet…',
    'Loss landscape': 'Verlustlandschaft',
    'Measuring tools': 'Messwerkzeuge',
    Measure: 'Messen',
    'Miss ruler': 'Abweichungslineal',
    'from the arc at step k to its target': 'von der Bahn bei Schritt k zu ihrem Ziel',
    Probe: 'Sonde',
    'Click a point of the loss landscape: its arc is drawn on the chart. With more than two controls the landscape is a slice through the current iterate, and the point is that slice’s u.':
      'Einen Punkt der Verlustlandschaft anklicken: seine Bahn wird ins Diagramm gezeichnet. Bei mehr als zwei Steuergrößen ist die Landschaft ein Schnitt durch die aktuelle Iterierte, und der Punkt ist das u dieses Schnitts.',
    'Step size on the landscape': 'Schrittweite auf der Landschaft',
    'Gradient components over the iterations': 'Gradientenkomponenten über die Iterationen',
    'The Hessian is known once the landscape is drawn (scroll to it).':
      'Die Hesse-Matrix ist bekannt, sobald die Landschaft gezeichnet ist (dorthin scrollen).',
    'Step or play: each iteration shown adds its gradient.':
      'Schritt oder Abspielen: jede gezeigte Iteration fügt ihren Gradienten hinzu.',
    'waiting for the arc…': 'warte auf die Bahn…',
    converges: 'konvergiert',
    'converges, flipping sign': 'konvergiert mit wechselndem Vorzeichen',
    'neither grows nor shrinks': 'wächst nicht und schrumpft nicht',
    diverges: 'divergiert',
    'The probe needs the landscape, which is off for this problem.':
      'Die Sonde braucht die Landschaft, die für dieses Problem aus ist.',
    'This problem is too large to simulate on the page.':
      'Dieses Problem ist zu groß, um es auf der Seite zu simulieren.',
    'Keyframe the ruler measures': 'Keyframe, den das Lineal misst',
    'dφ/du₁ and dφ/du₂ per iteration, with their signs':
      'dφ/du₁ und dφ/du₂ je Iteration, mit ihren Vorzeichen',
    "Measuring tools: the miss ruler, a probe on the landscape, a step-size slider, the gradient's signs":
      'Messwerkzeuge: das Abweichungslineal, eine Sonde auf der Landschaft, ein Schrittweitenregler, die Vorzeichen des Gradienten',
    "Measure: the miss ruler, a probe on the landscape, a step-size slider, the gradient's signs":
      'Messen: das Abweichungslineal, eine Sonde auf der Landschaft, ein Schrittweitenregler, die Vorzeichen des Gradienten',

    // The systems' settings seen on the main views
    'Physics: smoke': 'Physik: Rauch',
    'Floor height': 'Bodenhöhe',
    'Ledge height': 'Simshöhe',
    'Ledge width': 'Simsbreite',
    'Contact handling': 'Kontaktbehandlung',
    'Air drag b': 'Luftwiderstand b',
    'Grid cells n': 'Gitterzellen n',
    'Target blur σ': 'Zielunschärfe σ',
    'Smoothness in time μ': 'Glattheit in der Zeit μ',
    'density ρ': 'Dichte ρ',
    'Loading the time slider…': 'Der Zeitregler wird geladen…',
    'Timestep of the chain drawn': 'Gezeigter Zeitschritt der Kette',

    // The transport's other tool tips
    'Pause the optimization (Space or P)': 'Die Optimierung anhalten (Leertaste oder P)',
    'Pause: the run has stopped (see Status); while playing, every change is solved at once (Space or P)':
      'Pause: der Lauf hat angehalten (siehe Status); beim Abspielen wird jede Änderung sofort gelöst (Leertaste oder P)',
    'Present (F): chart, numbers and table on one screen in large type, fullscreen where allowed':
      'Präsentieren (F): Diagramm, Zahlen und Tabelle auf einem Bildschirm in großer Schrift, im Vollbild, wo erlaubt',
    'Add keyframe: half-way along the arc, where the arc is now':
      'Keyframe hinzufügen: auf halbem Weg entlang der Bahn, wo die Bahn jetzt ist',
    'Remove: the last keyframe cannot be removed':
      'Entfernen: der letzte Keyframe kann nicht entfernt werden',
    'Distance from the arc’s point at step k to this target, at the current iterate':
      'Abstand vom Punkt der Bahn bei Schritt k zu diesem Ziel, bei der aktuellen Iterierten',
    'Drag the target (arrow keys move it)': 'Das Ziel ziehen (die Pfeiltasten bewegen es)',

    // The lesson's frame
    'The method, step by step': 'Die Methode, Schritt für Schritt',
    'the lecture’s steps with this iterate’s numbers':
      'die Schritte der Vorlesung mit den Zahlen dieser Iterierten',
    'Lesson steps': 'Lektionsschritte',
    'Previous lesson step (B or PageUp)': 'Voriger Lektionsschritt (B oder Bild auf)',
    'Next lesson step (N or PageDown)': 'Nächster Lektionsschritt (N oder Bild ab)',
    '◀ Previous': '◀ Voriger',
    'Next ▶': 'Nächster ▶',
    'predicted arc (dashed)': 'vorhergesagte Bahn (gestrichelt)',
    start: 'Start',
    'along d1 (orthonormal)': 'entlang d1 (orthonormal)',
    'along d2 (orthonormal)': 'entlang d2 (orthonormal)',

    // The lesson's worked prose (lessonPanel.ts: a sentence's markup is part of its key)
    'Controls (“god forces”)': 'Steuergrößen („Gotteskräfte“)',
    Objective: 'Zielfunktion',
    Sensitivities: 'Sensitivitäten',
    Update: 'Aktualisierung',
    '2. Controls: what the optimizer may change': '2. Steuergrößen: was der Optimierer ändern darf',
    '3. Objective: one number that says how far from the goal':
      '3. Zielfunktion: eine Zahl, die sagt, wie weit es bis zum Ziel ist',
    '4. Sensitivities: how each state moves when u moves':
      '4. Sensitivitäten: wie sich jeder Zustand bewegt, wenn sich u bewegt',
    '5. Update: move u against the gradient': '5. Aktualisierung: u gegen den Gradienten bewegen',
    'The acceleration during that step (m/s²): gravity and the god force:':
      'Die Beschleunigung während dieses Schritts (m/s²): Schwerkraft und die Gotteskraft:',
    'In the lecture’s example u is the initial velocity. The <strong>green arrow</strong> on the chart is v₀ (highlighted now).':
      'Im Beispiel der Vorlesung ist u die Anfangsgeschwindigkeit. Der <strong>grüne Pfeil</strong> im Diagramm ist v₀ (jetzt hervorgehoben).',
    'In the lecture’s example u is the initial velocity, and here also a god force per step. The <strong>green arrow</strong> on the chart is v₀ (highlighted now).':
      'Im Beispiel der Vorlesung ist u die Anfangsgeschwindigkeit, und hier auch eine Gotteskraft je Schritt. Der <strong>grüne Pfeil</strong> im Diagramm ist v₀ (jetzt hervorgehoben).',
    'The states follow from u by simulation, x = x(u): the method stacks all of spacetime, x = [x₀, …, x<sub>N</sub>], and changes u so the whole arc meets the goal.':
      'Die Zustände folgen durch Simulation aus u, x = x(u): das Verfahren stapelt die ganze Raumzeit, x = [x₀, …, x<sub>N</sub>], und ändert u so, dass die ganze Bahn das Ziel erfüllt.',
    'Each keyframe k adds its weighted squared miss at its step s<sub>k</sub>:':
      'Jeder Keyframe k trägt seine gewichtete quadrierte Abweichung bei seinem Schritt s<sub>k</sub> bei:',
    'Each keyframe k adds its weighted squared miss at its step s<sub>k</sub>; the effort term keeps the god forces small:':
      'Jeder Keyframe k trägt seine gewichtete quadrierte Abweichung bei seinem Schritt s<sub>k</sub> bei; der Aufwandsterm hält die Gotteskräfte klein:',
    'The recursion runs alongside the simulation (forward sensitivities, one column per control):':
      'Die Rekursion läuft neben der Simulation mit (Vorwärtssensitivitäten, eine Spalte je Steuergröße):',
    'The chain rule, worked to numbers:': 'Die Kettenregel, bis zu den Zahlen ausgerechnet:',
    '(no keyframe after this control’s step)': '(kein Keyframe nach dem Schritt dieser Steuergröße)',
    'fixed-step gradient descent': 'Gradientenabstieg mit fester Schrittweite',
    'gradient descent with a backtracking line search': 'Gradientenabstieg mit Backtracking-Liniensuche',
    'Nesterov momentum': 'Nesterov-Momentum',
    'Gauss–Newton / Levenberg–Marquardt': 'Gauß–Newton / Levenberg–Marquardt',
    'L-BFGS (a quasi-Newton method with a Wolfe line search)':
      'L-BFGS (ein Quasi-Newton-Verfahren mit Wolfe-Liniensuche)',
    'That factor is below −1: every step overshoots further than the last, so fixed-step descent <strong>diverges</strong>; α must stay under 2/λ<sub>max</sub>.':
      'Dieser Faktor liegt unter −1: jeder Schritt schießt weiter über als der vorige, also <strong>divergiert</strong> der Abstieg mit fester Schrittweite; α muss unter 2/λ<sub>max</sub> bleiben.',
    '(This limit is about fixed-step GD; the method of this run adapts its step.)':
      '(Diese Grenze gilt für GD mit fester Schrittweite; das Verfahren dieses Laufs passt seinen Schritt an.)',
    'The stability limit 2/λ<sub>max</sub> is not estimated for a problem of this size.':
      'Die Stabilitätsgrenze 2/λ<sub>max</sub> wird für ein Problem dieser Größe nicht geschätzt.',
    'On the chart, the dashed arc is what the sensitivities predicted for the step just taken, x<sub>i</sub> + (dx<sub>i</sub>/du) Δu, beside the re-simulated arc (see the note below).':
      'Im Diagramm ist die gestrichelte Bahn das, was die Sensitivitäten für den eben gemachten Schritt vorhergesagt haben, x<sub>i</sub> + (dx<sub>i</sub>/du) Δu, neben der neu simulierten Bahn (siehe den Hinweis unten).',
    '“Trajectories” figure': 'Abbildung „Trajektorien“',
    'shown again when the target is let go': 'wieder gezeigt, sobald das Ziel losgelassen ist',
    'shown once the optimizer has taken a step (from iteration 1 on)':
      'gezeigt, sobald der Optimierer einen Schritt gemacht hat (ab Iteration 1)',
    'waiting for the run’s first iterate': 'warte auf die erste Iterierte des Laufs',
    'Waiting for the solver…': 'Warte auf den Löser…',
    // Why a model is nonlinear in u (each system's `nonlinearity`), in the predicted arc's note
    'drag: its force c·|v − w|·(v − w) grows with the square of the speed':
      'Luftwiderstand: seine Kraft c·|v − w|·(v − w) wächst mit dem Quadrat der Geschwindigkeit',
    'the contacts: when and where the ball bounces moves with the controls':
      'die Kontakte: wann und wo der Ball aufprallt, verschiebt sich mit den Steuergrößen',
    'the springs: each pulls along the line between its two particles, by how far apart they are, and both move with the controls':
      'die Federn: jede zieht entlang der Linie zwischen ihren beiden Teilchen, je nach deren Abstand, und beide bewegen sich mit den Steuergrößen',
    'advection: the flow carries the smoke and itself, and where each cell’s smoke comes from moves with the controls':
      'Advektion: die Strömung trägt den Rauch und sich selbst, und woher der Rauch einer Zelle kommt, verschiebt sich mit den Steuergrößen',
    'its dynamics': 'seine Dynamik',
    // The systems without the lecture's numbers, as the lesson names them
    'bouncing ball': 'springender Ball',
    rope: 'Seil',
    // The smoke's own lesson (its system's lessonText)
    'The controls. At every step the wind pushes on every face of the grid: one force per velocity sample and step, u = (f₀, …, f_N−1), 2 n (n − 1) N numbers: 483,840 at n = 64 and N = 60. The density ρ is only carried by the velocity, and the objective φ(u) = Σₖ wₖ ‖ρ(tₖ) − ρ*ₖ‖² / n² + effort · Σᵢ ‖fᵢ‖² asks it to match the target image at each keyframe.':
      'Die Steuergrößen. Bei jedem Schritt drückt der Wind auf jede Fläche des Gitters: eine Kraft je Geschwindigkeitswert und Schritt, u = (f₀, …, f_N−1), 2 n (n − 1) N Zahlen: 483.840 bei n = 64 und N = 60. Die Dichte ρ wird nur von der Geschwindigkeit getragen, und die Zielfunktion φ(u) = Σₖ wₖ ‖ρ(tₖ) − ρ*ₖ‖² / n² + Aufwand · Σᵢ ‖fᵢ‖² verlangt, dass sie bei jedem Keyframe dem Zielbild gleicht.',
    'Why only the adjoint can afford them. Forward sensitivities or finite differences cost one simulation per control: half a million simulations for one gradient. The adjoint runs backwards once, λᵢ = (∂S/∂xᵢ)ᵀ λᵢ₊₁ + ∂φ/∂xᵢ, and then every ∂φ/∂fᵢ = (∂S/∂fᵢ)ᵀ λᵢ₊₁ comes at once, for about the price of two simulations.':
      'Warum nur die adjungierte Methode sie sich leisten kann. Vorwärtssensitivitäten oder finite Differenzen kosten eine Simulation je Steuergröße: eine halbe Million Simulationen für einen Gradienten. Die adjungierte Methode läuft einmal rückwärts, λᵢ = (∂S/∂xᵢ)ᵀ λᵢ₊₁ + ∂φ/∂xᵢ, und dann kommt jedes ∂φ/∂fᵢ = (∂S/∂fᵢ)ᵀ λᵢ₊₁ auf einmal, für etwa den Preis von zwei Simulationen.',
    'What the projection does. Each step makes the wind incompressible: it solves the Poisson equation ∇²p = ∇·u* and subtracts the pressure gradient, u = u* − ∇p, so that ∇·u = 0: the smoke is pushed around, never squeezed or created. The exact projection P = I − G L⁻¹ D is a fixed linear map and symmetric, so the backward pass applies the same P.':
      'Was die Projektion tut. Jeder Schritt macht den Wind inkompressibel: er löst die Poisson-Gleichung ∇²p = ∇·u* und zieht den Druckgradienten ab, u = u* − ∇p, sodass ∇·u = 0: der Rauch wird herumgeschoben, nie zusammengedrückt oder erzeugt. Die exakte Projektion P = I − G L⁻¹ D ist eine feste lineare Abbildung und symmetrisch, also wendet der Rückwärtsdurchlauf dasselbe P an.',

    // The settings' tool tips and choices: the systems' parameter tables (label, describe, choices),
    // the presets, the control modes and the optimizers' step-size fields
    'A ball thrown under gravity, with optional air drag in a constant wind (the lecture).':
      'Ein unter Schwerkraft geworfener Ball, wahlweise mit Luftwiderstand in konstantem Wind (die Vorlesung).',
    'Gravitational acceleration in m/s² (positive pulls towards −y)':
      'Schwerebeschleunigung in m/s² (positiv zieht nach −y)',
    'Quadratic drag coefficient c in 1/m (acceleration −c|v−w|(v−w)); 0 turns drag off':
      'Quadratischer Widerstandsbeiwert c in 1/m (Beschleunigung −c|v−w|(v−w)); 0 schaltet den Widerstand ab',
    'Constant wind [wx, wy] in m/s (felt only through drag)':
      'Konstanter Wind [wx, wy] in m/s (nur über den Widerstand spürbar)',
    'Wind w': 'Wind w',
    'Initial velocity v₀': 'Anfangsgeschwindigkeit v₀',
    'Per-step forces aᵢ': 'Kräfte je Schritt aᵢ',
    'Both v₀ and aᵢ': 'Beides, v₀ und aᵢ',
    'Hand position per step': 'Handposition je Schritt',
    'Smooth wind per step (k × k bumps)': 'Glatter Wind je Schritt (k × k Beulen)',
    'Which controls the optimizer may change: the initial velocity (the lecture), an acceleration aᵢ at every step (god forces), or both':
      'Welche Steuergrößen der Optimierer ändern darf: die Anfangsgeschwindigkeit (die Vorlesung), eine Beschleunigung aᵢ bei jedem Schritt (Gotteskräfte) oder beides',
    'Effort weight λ': 'Aufwandsgewicht λ',
    'Weight of the effort term λ · Σ|aᵢ|² (acts only on per-step forces)':
      'Gewicht des Aufwandsterms λ · Σ|aᵢ|² (wirkt nur auf Kräfte je Schritt)',
    'A ball over a floor, with optional walls and a ledge: restitution, impact friction, gravity and drag, and contacts by time of impact or naively.':
      'Ein Ball über einem Boden, wahlweise mit Wänden und einem Sims: Stoßzahl, Reibung beim Aufprall, Schwerkraft und Widerstand, Kontakte nach Aufprallzeitpunkt oder naiv.',
    'Gravitational acceleration, pulling towards −y when positive (Earth: 9.8).':
      'Schwerebeschleunigung, zieht nach −y, wenn positiv (Erde: 9,8).',
    'Quadratic air drag: the acceleration −c |v − w| (v − w). 0 turns drag off.':
      'Quadratischer Luftwiderstand: die Beschleunigung −c |v − w| (v − w). 0 schaltet den Widerstand ab.',
    'Constant wind velocity [wx, wy], felt only through the drag.':
      'Konstante Windgeschwindigkeit [wx, wy], nur über den Widerstand spürbar.',
    'Time of impact': 'Aufprallzeitpunkt',
    'Naive (reflect at the end of the step)': 'Naiv (am Ende des Schritts spiegeln)',
    'How a bounce inside a timestep is computed.':
      'Wie ein Aufprall innerhalb eines Zeitschritts berechnet wird.',
    'Restitution e': 'Stoßzahl e',
    'The normal velocity after a bounce is −e times the one before: 1 is perfectly elastic, 0 does not bounce.':
      'Die Normalgeschwindigkeit nach einem Aufprall ist das −e-Fache der vorigen: 1 ist vollkommen elastisch, bei 0 springt der Ball nicht.',
    'Friction μ': 'Reibung μ',
    'Coulomb friction at impact: the sideways velocity loses at most μ (1 + e) times the normal speed, and stops if that is more than it has. 0: no friction.':
      'Coulomb-Reibung beim Aufprall: die seitliche Geschwindigkeit verliert höchstens das μ (1 + e)-Fache der Normalgeschwindigkeit und kommt zum Stillstand, wenn das mehr ist, als sie hat. 0: keine Reibung.',
    'Height y of the floor. Start the ball above it.': 'Höhe y des Bodens. Den Ball darüber starten.',
    Walls: 'Wände',
    None: 'Keine',
    Left: 'Links',
    Right: 'Rechts',
    Both: 'Beide',
    'Which vertical walls there are (each as tall as the scene).':
      'Welche senkrechten Wände es gibt (jede so hoch wie die Szene).',
    'Left wall x': 'Linke Wand x',
    'Position x of the left wall; the ball stays to its right. Keep it left of the start.':
      'Lage x der linken Wand; der Ball bleibt rechts von ihr. Links vom Start lassen.',
    'Right wall x': 'Rechte Wand x',
    'Position x of the right wall; the ball stays to its left. Keep it right of the start.':
      'Lage x der rechten Wand; der Ball bleibt links von ihr. Rechts vom Start lassen.',
    Ledge: 'Sims',
    Off: 'Aus',
    'A raised ledge (a solid block on the floor) to land on, for bank shots.':
      'Ein erhöhter Sims (ein fester Block auf dem Boden) zum Landen, für Bandenwürfe.',
    'Height y of the ledge top, absolute like the floor (not measured from the floor): the block reaches from the floor up to it.':
      'Höhe y der Oberkante des Simses, absolut wie der Boden (nicht vom Boden aus gemessen): der Block reicht vom Boden bis dorthin.',
    'Ledge left end x': 'Linkes Ende des Simses x',
    'Where the ledge begins (its left end), in x.': 'Wo der Sims beginnt (sein linkes Ende), in x.',
    'How far the ledge reaches to the right of its left end.':
      'Wie weit der Sims von seinem linken Ende nach rechts reicht.',
    'Bouncing ball: bank shot onto the ledge': 'Springender Ball: Bandenwurf auf den Sims',
    'Bouncing ball: two bounces': 'Springender Ball: zwei Aufpraller',
    'Bouncing ball: egg into a cup (off the wall, from above)':
      'Springender Ball: Ei in einen Becher (über die Wand, von oben)',
    'A chain of particles joined by damped springs under gravity, held at one end: move the hand, or push every particle.':
      'Eine Kette von Teilchen, durch gedämpfte Federn verbunden, unter Schwerkraft, an einem Ende gehalten: die Hand bewegen oder jedes Teilchen stoßen.',
    'Particles M': 'Teilchen M',
    'Number of particles in the chain (M − 1 springs join them).':
      'Anzahl der Teilchen in der Kette (M − 1 Federn verbinden sie).',
    'Particle mass m': 'Teilchenmasse m',
    'Mass of each particle.': 'Masse jedes Teilchens.',
    'Spring stiffness k': 'Federsteifigkeit k',
    'Force per metre of stretch of each spring. Stiffer springs stretch less but vibrate faster: the step must stay below the stability limit.':
      'Kraft je Meter Dehnung jeder Feder. Steifere Federn dehnen sich weniger, schwingen aber schneller: der Schritt muss unter der Stabilitätsgrenze bleiben.',
    'Rest length l': 'Ruhelänge l',
    'Length of each spring when it pulls and pushes with no force.':
      'Länge jeder Feder, wenn sie weder zieht noch drückt.',
    'Spring damping c': 'Federdämpfung c',
    'Damping along each spring (against its rate of stretch); a swinging rope is not slowed by it.':
      'Dämpfung entlang jeder Feder (gegen ihre Dehnungsrate); ein schwingendes Seil wird dadurch nicht gebremst.',
    'Gravitational acceleration; positive pulls towards −y.': 'Schwerebeschleunigung; positiv zieht nach −y.',
    'Linear air drag on each particle: acceleration −b v. 0 turns it off.':
      'Linearer Luftwiderstand auf jedes Teilchen: Beschleunigung −b v. 0 schaltet ihn ab.',
    'First particle': 'Erstes Teilchen',
    "Whether the first particle is pinned at the start position or free. With the 'hand' controls it is held by the hand whatever this says.":
      'Ob das erste Teilchen an der Startposition festgehalten wird oder frei ist. Mit der Steuerung „Hand“ hält es die Hand, was immer hier steht.',
    Free: 'Frei',
    Integrator: 'Integrator',
    'How a step advances the springs: symplectic Euler keeps the energy bounded, explicit Euler is the lecture’s.':
      'Wie ein Schritt die Federn fortschreibt: das symplektische Euler-Verfahren hält die Energie beschränkt, das explizite ist das der Vorlesung.',
    'Symplectic Euler': 'Symplektisches Euler-Verfahren',
    'Explicit Euler': 'Explizites Euler-Verfahren',
    'Initial direction': 'Anfangsrichtung',
    'Direction of the straight rope at step 0, from the first particle (−90 hangs straight down, 0 points to +x).':
      'Richtung des geraden Seils bei Schritt 0, vom ersten Teilchen aus (−90 hängt gerade nach unten, 0 zeigt nach +x).',
    'Rope: crack the whip': 'Seil: die Peitsche knallen lassen',
    'Rope: lasso (the tip at rest on a target)': 'Seil: Lasso (die Spitze ruht auf einem Ziel)',
    'Rope: hang (forces hold the middle)': 'Seil: hängen (Kräfte halten die Mitte)',
    Smoke: 'Rauch',
    'A puff of smoke in a 2-D fluid, steered by wind into target shapes (density keyframes).':
      'Eine Rauchwolke in einer 2-D-Strömung, vom Wind in Zielformen gelenkt (Dichte-Keyframes).',
    'Cells per side of the square grid (n × n cells of size 1/n).':
      'Zellen je Seite des quadratischen Gitters (n × n Zellen der Größe 1/n).',
    'Pressure projection': 'Druckprojektion',
    'How the velocity is made divergence-free each step.':
      'Wie die Geschwindigkeit bei jedem Schritt divergenzfrei gemacht wird.',
    'Exact (fast Poisson solve)': 'Exakt (schnelle Poisson-Lösung)',
    'Jacobi sweeps': 'Jacobi-Durchläufe',
    Boundary: 'Rand',
    'What the square’s edges are: solid walls, or periodic (what leaves one side enters the opposite one).':
      'Was die Ränder des Quadrats sind: feste Wände oder periodisch (was eine Seite verlässt, tritt an der gegenüberliegenden ein).',
    'Solid walls': 'Feste Wände',
    Periodic: 'Periodisch',
    'Jacobi sweeps K': 'Jacobi-Durchläufe K',
    'Sweeps of the Jacobi projection (read only when the projection is Jacobi).':
      'Durchläufe der Jacobi-Projektion (nur gelesen, wenn die Projektion Jacobi ist).',
    'Buoyancy β': 'Auftrieb β',
    'Upward acceleration per unit density (0: none; positive: the smoke rises).':
      'Beschleunigung nach oben je Einheit Dichte (0: keine; positiv: der Rauch steigt).',
    'Puff radius R': 'Wolkenradius R',
    'Radius of the starting puff; the target shapes are sized from it (the square is 1 m).':
      'Radius der Anfangswolke; nach ihm richtet sich die Größe der Zielformen (das Quadrat misst 1 m).',
    'Width of the blur applied to both densities before they are compared (0: none); a wider blur lets a distant target pull.':
      'Breite der Unschärfe, die beide Dichten vor dem Vergleich erhalten (0: keine); eine breitere Unschärfe lässt ein fernes Ziel ziehen.',
    'Weight of μ Σ ‖f_{i+1} − f_i‖² in the objective: forces that change from one step to the next cost this much (0: none).':
      'Gewicht von μ Σ ‖f_{i+1} − f_i‖² in der Zielfunktion: Kräfte, die sich von einem Schritt zum nächsten ändern, kosten so viel (0: nichts).',
    'Source rate': 'Quellrate',
    'Density added per second inside the source disk (0: no source).':
      'Dichte, die je Sekunde in der Quellscheibe hinzukommt (0: keine Quelle).',
    'Source x': 'Quelle x',
    'Centre of the source disk, x (the square is 1 m).': 'Mitte der Quellscheibe, x (das Quadrat misst 1 m).',
    'Source y': 'Quelle y',
    'Centre of the source disk, y.': 'Mitte der Quellscheibe, y.',
    'Source radius': 'Quellradius',
    'Radius of the source disk.': 'Radius der Quellscheibe.',
    'Wind lattice k': 'Windgitter k',
    'Bumps per side of the coarse wind basis (the wind control mode: 2 k² controls per step).':
      'Beulen je Seite der groben Windbasis (die Steuerung durch Wind: 2 k² Steuergrößen je Schritt).',
    'Smoke: move the puff': 'Rauch: die Wolke verschieben',
    'Smoke: puff to ring': 'Rauch: von der Wolke zum Ring',
    'Smoke: split in two': 'Rauch: in zwei teilen',
    'Smoke: form a letter': 'Rauch: einen Buchstaben formen',
    "Smoke: DiffTaichi's task (initial velocity, 110 × 110, 6 Jacobi sweeps)":
      'Rauch: die Aufgabe von DiffTaichi (Anfangsgeschwindigkeit, 110 × 110, 6 Jacobi-Durchläufe)',
    'Learning rate': 'Lernrate',
    'Line search: the first iteration tries this step, later ones grow the last accepted one; it is halved until φ falls enough (Armijo)':
      'Liniensuche: die erste Iteration probiert diese Schrittweite, spätere vergrößern die zuletzt angenommene; sie wird halbiert, bis φ genug fällt (Armijo)',
    'Nesterov momentum: v ← β v + dφ/du; u ← u − step · (dφ/du + β v)':
      'Nesterov-Momentum: v ← β v + dφ/du; u ← u − Schrittweite · (dφ/du + β v)',
    'Adam: each component moves by about this much per iteration, scaled by its gradient history':
      'Adam: jede Komponente bewegt sich um etwa so viel je Iteration, skaliert mit ihrer Gradientengeschichte',
    'Gauss–Newton solves for its own step (damped by Levenberg–Marquardt); this value is not used':
      'Gauß–Newton berechnet seinen Schritt selbst (gedämpft nach Levenberg–Marquardt); dieser Wert wird nicht benutzt',
    'L-BFGS: the first line search tries this step along −dφ/du (2φ/|dφ/du|² if 1000× off that); later ones try the quasi-Newton step 1 (strong Wolfe conditions)':
      'L-BFGS: die erste Liniensuche probiert diese Schrittweite entlang −dφ/du (2φ/|dφ/du|², wenn sie 1000-fach daneben liegt); spätere probieren den Quasi-Newton-Schritt 1 (starke Wolfe-Bedingungen)',
    'Largest relative difference max_j |g_j − g′_j| / max_j |g_j| between this gradient and the other methods’ at the same iterate; for a method too costly in full, |g·d − φ′(u)[d]| / (|g| |d|) along one fixed direction d':
      'Größte relative Abweichung max_j |g_j − g′_j| / max_j |g_j| zwischen diesem Gradienten und dem der anderen Methoden an derselben Iterierten; für eine Methode, die vollständig zu teuer ist, |g·d − φ′(u)[d]| / (|g| |d|) entlang einer festen Richtung d',
    'check: the other methods cost too much at this size':
      'Prüfung: die anderen Methoden kosten bei dieser Größe zu viel',
    and: 'und',
    // The stability gauge's zones
    smooth: 'glatt',
    oscillates: 'schwingt',
    'timing…': 'wird gemessen…',
    On: 'An',
    // The smoke's target shapes
    'Puff (a disk)': 'Wolke (eine Scheibe)',
    Ring: 'Ring',
    'Two puffs': 'Zwei Wolken',
    // The discontinuity lab (views/discontinuityLab.ts, labText.ts)
    'φ along a line through the current iterate, with three slopes':
      'φ entlang einer Geraden durch die aktuelle Iterierte, mit drei Steigungen',
    Along: 'Entlang',
    'control number': 'Nummer der Steuergröße',
    Narrower: 'Schmaler',
    Wider: 'Breiter',
    'Auto range': 'Bereich automatisch',
    'Narrower: half the range of s': 'Schmaler: der halbe Bereich von s',
    'Wider: twice the range of s': 'Breiter: der doppelte Bereich von s',
    'Auto range: twice the way to the bottom of φ along the line':
      'Bereich automatisch: der doppelte Weg bis zum Tiefpunkt von φ entlang der Geraden',
    'Close the discontinuity lab': 'Das Unstetigkeitslabor schließen',
    'Computing the slice…': 'Der Schnitt wird berechnet…',
    'Discontinuity lab: close it': 'Unstetigkeitslabor: schließen',
    "Discontinuity lab: φ along a line with three slopes, in the chart's place":
      'Unstetigkeitslabor: φ entlang einer Geraden mit drei Steigungen, an der Stelle des Diagramms',
    'the gradient ∇φ': 'der Gradient ∇φ',
    'one control (by number)': 'eine Steuergröße (nach Nummer)',
    'automatic range': 'automatischer Bereich',
    's along ∇φ/|∇φ|': 's entlang ∇φ/|∇φ|',
    'φ(s), naive contacts': 'φ(s), naive Kontakte',
    'φ of the motion (time of impact)': 'φ der Bewegung (Aufprallzeitpunkt)',
    'adjoint slope (solid)': 'adjungierte Steigung (durchgezogen)',
    'forward slope (dashed)': 'Vorwärtssteigung (gestrichelt)',
    'finite differences of the motion (dotted)': 'finite Differenzen der Bewegung (gepunktet)',
    'finite differences (dotted)': 'finite Differenzen (gepunktet)',
    'FD straddles a change (×)': 'FD überspannt einen Wechsel (×)',
    'contacts change (count or step)': 'Kontakte wechseln (Anzahl oder Schritt)',
    'current iterate (s = 0)': 'aktuelle Iterierte (s = 0)',
    's = %{x:.6g}<br>φ = %{y:.8g}<br>contacts: %{customdata}<extra></extra>':
      's = %{x:.6g}<br>φ = %{y:.8g}<br>Kontakte: %{customdata}<extra></extra>',
    's = %{x:.6g}<br>φ of the motion (time of impact) = %{y:.8g}<extra></extra>':
      's = %{x:.6g}<br>φ der Bewegung (Aufprallzeitpunkt) = %{y:.8g}<extra></extra>',
    'finite differences straddle a contact change here<extra></extra>':
      'finite Differenzen überspannen hier einen Kontaktwechsel<extra></extra>',
    'contacts %{text} at s = %{x:.6g}<extra></extra>': 'Kontakte %{text} bei s = %{x:.6g}<extra></extra>',
    'adjoint g·d': 'adjungiert g·d',
    'forward 2r·(J d)': 'vorwärts 2r·(J d)',
    'a bounce appears': 'ein Aufprall entsteht',
    'a bounce disappears': 'ein Aufprall verschwindet',
    'There are more changes than the lab locates (16); zoom in to see them.':
      'Es gibt mehr Wechsel, als das Labor ortet (16); hineinzoomen, um sie zu sehen.',
    'This system has no contacts, so φ has no jumps or kinks to show.':
      'Dieses System hat keine Kontakte, also hat φ keine Sprünge oder Knicke zu zeigen.',
    // The smoke's field view (views/fieldView.ts)
    'Wind arrows': 'Windpfeile',
    'Show the wind that steers the shown step (the controls), thinned to a 16 × 16 lattice':
      'Den Wind zeigen, der den gezeigten Schritt lenkt (die Steuergrößen), ausgedünnt auf ein 16 × 16-Gitter',
    'What a press on the image does': 'Was ein Druck auf das Bild tut',
    Move: 'Verschieben',
    Paint: 'Malen',
    Erase: 'Radieren',
    'Paint the selected target with the brush (arrow keys move the brush, Space paints)':
      'Das gewählte Ziel mit dem Pinsel bemalen (die Pfeiltasten bewegen den Pinsel, die Leertaste malt)',
    'Erase from the selected target with the brush (arrow keys move the brush, Space erases)':
      'Mit dem Pinsel vom gewählten Ziel radieren (die Pfeiltasten bewegen den Pinsel, die Leertaste radiert)',
    Brush: 'Pinsel',
    Small: 'Klein',
    Medium: 'Mittel',
    Large: 'Groß',
    'Clear painting': 'Bemalung löschen',
    "Remove the brush strokes from the selected keyframe's target (Undo brings them back)":
      'Die Pinselstriche vom Ziel des gewählten Keyframes entfernen (Rückgängig holt sie zurück)',
    'Play the motion of the shown iterate from the slider’s timestep':
      'Die Bewegung der gezeigten Iterierten ab dem Zeitschritt des Reglers abspielen',
    'Play motion of the shown iterate from the slider’s timestep':
      'Bewegung der gezeigten Iterierten ab dem Zeitschritt des Reglers abspielen',
    // Why the gradient check differs (core/checkVerdict.ts checkCaseText)
    'the methods agree': 'die Methoden stimmen überein',
    'round-off near a stationary point: the gradient is so small that the difference is finite differences’ own rounding, not an error':
      'Rundung nahe einem stationären Punkt: der Gradient ist so klein, dass die Abweichung die eigene Rundung der finiten Differenzen ist, kein Fehler',
    'a contact change inside the finite-difference stencil: a bounce appears or disappears between u − h and u + h, so finite differences measure a jump, not a slope':
      'ein Kontaktwechsel innerhalb der Differenzenschablone: ein Aufprall entsteht oder verschwindet zwischen u − h und u + h, also messen die finiten Differenzen einen Sprung, keine Steigung',
    'finite differences’ own truncation error (∝ h²): with steps h and 2h they differ by more than they differ from this gradient, so the gradient is as right as finite differences can tell':
      'der eigene Abbruchfehler der finiten Differenzen (∝ h²): mit den Schritten h und 2h weichen sie stärker voneinander ab als von diesem Gradienten, also ist der Gradient so richtig, wie finite Differenzen es sagen können',
    'the naive contact mode: its gradient is the derivative of a different simulation (one that reflects at the end of the step), not of the bouncing motion finite differences measure. With time of impact the three agree':
      'die naive Kontaktbehandlung: ihr Gradient ist die Ableitung einer anderen Simulation (einer, die am Ende des Schritts spiegelt), nicht der springenden Bewegung, die die finiten Differenzen messen. Mit dem Aufprallzeitpunkt stimmen die drei überein',
    'a real disagreement: these methods should agree here, so one of the derivatives is wrong':
      'eine echte Abweichung: diese Methoden sollten hier übereinstimmen, also ist eine der Ableitungen falsch',
    // Worksheet locks (locks.ts)
    'Locked by this worksheet’s link': 'Durch den Link dieses Arbeitsblatts gesperrt',
    // A run's stop, in presentation mode's status (readout.ts STOP_LABEL) and the iteration limit's banner
    Converged: 'Konvergiert',
    Stalled: 'Festgefahren',
    'Iteration limit': 'Iterationslimit',
    Diverged: 'Divergiert',
    'the last iteration': 'die letzte Iteration',
    'Each step gains little here: the objective is long and flat along some direction of the controls. Raise the iteration limit in Settings to go on, or move a keyframe.':
      'Jeder Schritt gewinnt hier wenig: die Zielfunktion ist entlang einer Richtung der Steuergrößen lang und flach. Das Iterationslimit in den Einstellungen erhöhen, um weiterzumachen, oder einen Keyframe verschieben.',

    // The sensitivity table's frame, pager and tool tips (sensitivityTable.ts, index.html)
    'Waiting for the first iterate…': 'Warte auf die erste Iterierte…',
    'step →': 'Schritt →',
    gradient: 'Gradient',
    objective: 'Zielfunktion',
    'gradient dφ/dc_j': 'Gradient dφ/dc_j',
    'gradient dφ/dc_j; objective φ on the first rows':
      'Gradient dφ/dc_j; Zielfunktion φ in den ersten Zeilen',
    '◀ steps': '◀ Schritte',
    'steps ▶': 'Schritte ▶',
    'Previous steps (the page before)': 'Vorige Schritte (die Seite davor)',
    'Next steps (the page after)': 'Nächste Schritte (die Seite danach)',
    'from step': 'ab Schritt',
    '◀ controls': '◀ Steuergrößen',
    'controls ▶': 'Steuergrößen ▶',
    'Previous controls': 'Vorige Steuergrößen',
    'Next controls': 'Nächste Steuergrößen',
    'from c': 'ab c',
    'Copy the block shown as a Markdown table (8 significant digits, as cli table --format md)':
      'Den gezeigten Block als Markdown-Tabelle kopieren (8 signifikante Stellen, wie cli table --format md)',
    'Copy the block shown as a LaTeX tabular (8 significant digits, as cli table --format latex)':
      'Den gezeigten Block als LaTeX-tabular kopieren (8 signifikante Stellen, wie cli table --format latex)',
    "Download the current iterate's table as CSV (as cli table --format csv: the shortest decimal within 1e-12)":
      'Die Tabelle der aktuellen Iterierten als CSV herunterladen (wie cli table --format csv: die kürzeste Dezimalzahl auf 1e-12 genau)',
    // Presentation mode's button (presentation.ts, presentationLoader.ts)
    'Exit presentation': 'Präsentation beenden',
    'Exit presentation (F): back to the full page with every panel':
      'Präsentation beenden (F): zurück zur ganzen Seite mit allen Tafeln',
    'Loading…': 'Wird geladen…',
    'Presentation mode could not be loaded (check the connection); press Present to try again.':
      'Der Präsentationsmodus konnte nicht geladen werden (die Verbindung prüfen); Präsentieren drücken, um es noch einmal zu versuchen.',
    // The solver's health (runController.ts) and the status line while it is stopped or followed
    'Solver stopped (see the message at the top)': 'Löser angehalten (siehe die Meldung oben)',
    'Following the target (solving at full speed)': 'Folgt dem Ziel (löst mit voller Geschwindigkeit)',
    'starts from the initial guess (no full copy of the controls was kept)':
      'beginnt bei der Anfangsschätzung (keine vollständige Kopie der Steuergrößen war behalten)',
    'resumes from the last drawn iterate': 'macht bei der zuletzt gezeigten Iterierten weiter',
    'Try the lecture example again': 'Das Beispiel der Vorlesung noch einmal versuchen',
    'Open the lecture example': 'Das Beispiel der Vorlesung öffnen',
    'A message from the solver could not be read.': 'Eine Nachricht des Lösers konnte nicht gelesen werden.',
    // The bodies a keyframe addresses (the systems' body names), in lists and the iteration limit's banner
    tip: 'Spitze',
    hand: 'Hand',
    anchor: 'Anker',
    ball: 'Ball',
    smoke: 'Rauch',
    // The readout's bounces when there are none (surfaces.ts bounceSummary)
    none: 'keine',

    // Share → Embed (embedDialog.ts)
    'Embed this scenario': 'Dieses Szenario einbetten',
    'Paste this into a slide or a web page: the chart and the play, step and reset buttons, sized to the frame, with this scenario. Tick what else it shows.':
      'Dies in eine Folie oder eine Webseite einfügen: das Diagramm und die Knöpfe Abspielen, Schritt und Zurücksetzen, passend zum Rahmen, mit diesem Szenario. Ankreuzen, was es außerdem zeigt.',
    'Also show': 'Außerdem zeigen',
    'the current iterate (readout)': 'die aktuelle Iterierte (Anzeige)',
    'the sensitivity table': 'die Sensitivitätstabelle',
    'the lesson panel': 'die Lektion',
    'the convergence chart': 'das Konvergenzdiagramm',
    'Frame size': 'Rahmengröße',
    '960 × 540 (16:9 slide)': '960 × 540 (16:9-Folie)',
    '800 × 600 (4:3 slide)': '800 × 600 (4:3-Folie)',
    '480 × 320 (the smallest)': '480 × 320 (die kleinste)',
    'start paused at iteration 0 (Play or Step in the slide)':
      'angehalten bei Iteration 0 beginnen (Abspielen oder Schritt in der Folie)',
    'The snippet': 'Der Code',
    'Copy snippet': 'Code kopieren',
    'Snippet copied.': 'Code kopiert.',
    'Copying is not allowed here: the snippet is selected, press Ctrl+C.':
      'Kopieren ist hier nicht erlaubt: der Code ist markiert, Strg+C drücken.',
    // The copy box when the clipboard is closed (copyDialog.ts)
    'The clipboard is not available here: the text is selected, press Ctrl+C (⌘C) to copy it.':
      'Die Zwischenablage ist hier nicht verfügbar: der Text ist markiert, zum Kopieren Strg+C (⌘C) drücken.',
    'Text to copy': 'Zu kopierender Text',
    'Close this box': 'Dieses Feld schließen',
    // The time slider and the history (timeSlider.ts, historyScrubber.ts, store.ts)
    'Play motion': 'Bewegung abspielen',
    'Pause motion': 'Bewegung anhalten',
    'Pause the motion': 'Die Bewegung anhalten',
    // Saving a figure, the table's exports and copies (figureButtons.ts, tableExports.ts)
    'The chart library is still loading: save the figure again in a moment.':
      'Die Diagrammbibliothek lädt noch: die Abbildung gleich noch einmal speichern.',
    'While the run streams only some of its controls reach the page: pause it (or let it converge), then export.':
      'Solange der Lauf streamt, erreichen nur einige seiner Steuergrößen die Seite: ihn anhalten (oder konvergieren lassen), dann exportieren.',
    'The table is being computed for the new settings: export again in a moment.':
      'Die Tabelle wird für die neuen Einstellungen berechnet: gleich noch einmal exportieren.',
    'The table is still filling in: copy it again in a moment.':
      'Die Tabelle füllt sich noch: gleich noch einmal kopieren.',
    // The charts' and the lazy views' loading lines (chartLoading.ts, lazyView.ts)
    'Loading charts…': 'Die Diagramme werden geladen…',
    'its file could not be fetched': 'seine Datei konnte nicht geholt werden',
    // The stalled run's banner and its remedy (readout.ts)
    'Nudge the controls and go on': 'Die Steuergrößen anstoßen und weitermachen',
    'Moves every control by 1 % of their size in a fixed random direction and runs again from there':
      'Verschiebt jede Steuergröße um 1 % ihrer Größe in eine feste zufällige Richtung und rechnet von dort weiter',
    'Nudge the controls and go on. Moves every control by 1 % of their size in a fixed random direction and runs again from there':
      'Die Steuergrößen anstoßen und weitermachen. Verschiebt jede Steuergröße um 1 % ihrer Größe in eine feste zufällige Richtung und rechnet von dort weiter',
    'it solves the linearized problem': 'es löst das linearisierte Problem',
    // Links and files (fileActions.ts) and the keyframes' limit (scenarioEditor.ts)
    'Opened the link’s scenario (Undo returns to yours).':
      'Das Szenario des Links wurde geöffnet (Rückgängig führt zu Ihrem zurück).',
    'Link copied: it opens this scenario.': 'Link kopiert: er öffnet dieses Szenario.',
    'The step size is kept: this problem’s stability limit is not known yet (it is not computed for very large problems).':
      'Die Schrittweite bleibt: die Stabilitätsgrenze dieses Problems ist noch nicht bekannt (für sehr große Probleme wird sie nicht berechnet).',
    // The lecture tour's bar (tour.ts, tourLoader.ts) and the default tour's stops (lectureTour.ts)
    'End tour': 'Tour beenden',
    'End the lecture tour (the app stays as it is)':
      'Die Vorlesungstour beenden (die App bleibt, wie sie ist)',
    'End the tour (the app stays as it is)': 'Die Tour beenden (die App bleibt, wie sie ist)',
    'Previous stop (PageUp, ← or B)': 'Vorige Station (Bild auf, ← oder B)',
    'Next stop (PageDown, → or N)': 'Nächste Station (Bild ab, → oder N)',
    'The lecture tour could not be loaded (check the connection); press Lecture tour to try again.':
      'Die Vorlesungstour konnte nicht geladen werden (die Verbindung prüfen); Vorlesungstour drücken, um es noch einmal zu versuchen.',
    'Gradient-based control of a simulation: the lecture':
      'Gradientenbasierte Steuerung einer Simulation: die Vorlesung',
    Controls: 'Steuergrößen',
    'Sensitivities: one step': 'Sensitivitäten: ein Schritt',
    'Sensitivities: the recursion': 'Sensitivitäten: die Rekursion',
    'Update: why it oscillates': 'Aktualisierung: warum sie schwingt',
    'The table, one iteration at a time': 'Die Tabelle, eine Iteration nach der anderen',
    Trajectories: 'Bahnen',
    'The landscape and the zigzag': 'Die Landschaft und der Zickzack',
    'Step 0.02 diverges': 'Schrittweite 0,02 divergiert',
    'God forces': 'Gotteskräfte',
    'The compromise': 'Der Kompromiss',
    'The bouncing ball': 'Der springende Ball',
    'The discontinuity lab': 'Das Unstetigkeitslabor',
    'The rope': 'Das Seil',
    'The simulation is a function, xᵢ₊₁ = S(xᵢ), applied nine times with Δt = 1 s. Each dot on the arc is one state xᵢ.':
      'Die Simulation ist eine Funktion, xᵢ₊₁ = S(xᵢ), neunmal angewandt mit Δt = 1 s. Jeder Punkt der Bahn ist ein Zustand xᵢ.',
    'What the optimizer may change: here the initial velocity u = v₀ (the green arrow). Every state follows from u by simulation.':
      'Was der Optimierer ändern darf: hier die Anfangsgeschwindigkeit u = v₀ (der grüne Pfeil). Jeder Zustand folgt aus u durch Simulation.',
    'One number says how far we are from the goal: the squared miss at step 9. At the first guess φ = 100.84.':
      'Eine Zahl sagt, wie weit wir vom Ziel entfernt sind: die quadrierte Abweichung bei Schritt 9. Bei der ersten Schätzung ist φ = 100,84.',
    'How each state moves when u moves: the start dx₀/du, and one step’s Jacobian dxᵢ/dxᵢ₋₁.':
      'Wie sich jeder Zustand bewegt, wenn sich u bewegt: der Anfang dx₀/du und die Jacobi-Matrix eines Schritts dxᵢ/dxᵢ₋₁.',
    'The recursion runs alongside the simulation, one column per control; the chain rule turns dx₉/du into the gradient.':
      'Die Rekursion läuft neben der Simulation mit, eine Spalte je Steuergröße; die Kettenregel macht aus dx₉/du den Gradienten.',
    'Move u against the gradient: u ← u − α∇φ with α = 0.01. That is the whole method.':
      'u gegen den Gradienten bewegen: u ← u − α∇φ mit α = 0,01. Das ist das ganze Verfahren.',
    'One fixed step multiplies the error by 1 − αλ. Above α = 2/λmax = 1/81 the iterates diverge.':
      'Ein fester Schritt multipliziert den Fehler mit 1 − αλ. Oberhalb von α = 2/λmax = 1/81 divergieren die Iterierten.',
    'Each press is one iteration: the states, the sensitivities, φ and the gradient, as on the slide.':
      'Jeder Druck ist eine Iteration: die Zustände, die Sensitivitäten, φ und der Gradient, wie auf der Folie.',
    'The table’s six iterations in one figure: each arc lands closer to the target.':
      'Die sechs Iterationen der Tabelle in einer Abbildung: jede Bahn landet näher am Ziel.',
    'φ over the two controls: a round bowl, both curvatures 162. With α = 0.01, just under the limit 2/162 = 1/81, each step overshoots the bottom: the path jumps from side to side and closes in.':
      'φ über den beiden Steuergrößen: eine runde Schüssel, beide Krümmungen 162. Mit α = 0,01, knapp unter der Grenze 2/162 = 1/81, schießt jeder Schritt über den Boden hinaus: der Pfad springt von Seite zu Seite und kommt näher.',
    'Twice the step, past the limit 1/81: each step overshoots further than the last, and the arc flies off.':
      'Der doppelte Schritt, über der Grenze 1/81: jeder Schritt schießt weiter hinaus als der vorige, und die Bahn fliegt davon.',
    'A force at every step (the purple arrows) is a control too: now the arc can pass through three keyframes.':
      'Eine Kraft bei jedem Schritt (die violetten Pfeile) ist auch eine Steuergröße: jetzt kann die Bahn durch drei Keyframes gehen.',
    'Two keyframes at the same step cannot both be met: the optimum is the point between them that the weights choose.':
      'Zwei Keyframes beim selben Schritt können nicht beide erreicht werden: das Optimum ist der Punkt zwischen ihnen, den die Gewichte wählen.',
    'A contact makes S piecewise: the ball bounces off the floor onto the ledge, and the gradient still finds the throw.':
      'Ein Kontakt macht S stückweise: der Ball prallt vom Boden auf den Sims, und der Gradient findet den Wurf trotzdem.',
    'φ along one line through u: where the contact changes, φ jumps, and the three slopes (adjoint, forward, finite differences) tell different stories.':
      'φ entlang einer Geraden durch u: wo der Kontakt wechselt, springt φ, und die drei Steigungen (adjungiert, vorwärts, finite Differenzen) erzählen Verschiedenes.',
    'Thousands of controls, one objective: the adjoint pays one backward sweep for the whole gradient.':
      'Tausende Steuergrößen, eine Zielfunktion: die adjungierte Methode zahlt einen Rückwärtsdurchlauf für den ganzen Gradienten.',
    // The page's parts by name, when one could not be loaded (viewTable.ts, lazyView.ts)
    'The targets': 'Die Ziele',
    'The compromise notice': 'Der Hinweis zum Kompromiss',
    'The keyframe panel': 'Die Keyframe-Tafel',
    'The convergence chart': 'Das Konvergenzdiagramm',
    'The sensitivity table': 'Die Sensitivitätstabelle',
    'The stability gauge': 'Die Stabilitätsanzeige',
    'The loss landscape': 'Die Verlustlandschaft',
    'The time slider': 'Der Zeitregler',
    'The field view': 'Die Feldansicht',
    'The lesson': 'Die Lektion',
    'The chart': 'Das Diagramm',
    'The landscape': 'Die Landschaft',
    // What a field allows, in its message (form.ts rangeWords, allowedText)
    'a number': 'eine Zahl',
    'a whole number': 'eine ganze Zahl',
    // A worksheet's locks in a sentence (lockRules.ts LOCK_WORDS, locks.ts)
    'Locked by this worksheet’s link: the targets and keyframes stay as they are.':
      'Durch den Link dieses Arbeitsblatts gesperrt: die Ziele und Keyframes bleiben, wie sie sind.',
    'the optimizer': 'der Optimierer',
    'the step size': 'die Schrittweite',
    'the momentum β': 'das Moment β',
    'the iteration limit': 'das Iterationslimit',
    'the gradient method': 'die Gradientenmethode',
    N: 'N',
    dt: 'dt',
    'the initial guess': 'die Anfangsschätzung',
    'the targets and keyframes': 'die Ziele und Keyframes',
    'the physics': 'die Physik',
    'the system and preset': 'das System und die Voreinstellung',
    // A ghost arc's direct label (mainChart.ts iterationLabel)
    'it.': 'It.',
    // The core's validation messages (scenario.ts, params.ts, problemShape.ts, the systems' checks):
    // the page puts them after the field's name (which stays the file's) and into its sentences.
    'must be a JSON object': 'muss ein JSON-Objekt sein',
    'must be an object': 'muss ein Objekt sein',
    'is not a scenario field': 'ist kein Feld eines Szenarios',
    'needs "version": 2 (version 1 has no systems)': 'braucht "version": 2 (Version 1 hat keine Systeme)',
    'is not a brush stroke field (known: mode, radius, points)':
      'ist kein Feld eines Pinselstrichs (bekannt: mode, radius, points)',
    missing: 'fehlend',
    'a list': 'eine Liste',
    object: 'ein Objekt',
    boolean: 'ein Wahrheitswert',
    'without bound': 'ohne Grenze',
    'Use symplectic Euler': 'Symplektischen Euler nehmen',
    'No dt makes it stable without air drag (a sideways vibration of the rope is undamped, and explicit Euler lets it grow at every dt): switch to symplectic Euler, or add air drag.':
      'Ohne Luftwiderstand macht kein dt es stabil (eine seitliche Schwingung des Seils ist ungedämpft, und der explizite Euler lässt sie bei jedem dt wachsen): zum symplektischen Euler wechseln oder Luftwiderstand hinzufügen.',
    'the link’s scenario is not valid URL text': 'das Szenario des Links ist kein gültiger URL-Text',
  },
  patterns: {
    // The core's validation messages (see above): {code…} parts are the file's words, kept
    'must be a finite number, got {v}': 'muss eine endliche Zahl sein, war {v}',
    'must be a whole number, got {v}': 'muss eine ganze Zahl sein, war {v}',
    'must be at least {a} and at most {b}, got {v}': 'muss mindestens {a} und höchstens {b} sein, war {v}',
    'must be greater than {a} and at most {b}, got {v}':
      'muss größer als {a} und höchstens {b} sein, war {v}',
    'must be at least {a} and below {b}, got {v}': 'muss mindestens {a} und unter {b} sein, war {v}',
    'must be a pair [x, y] of numbers, got {v}': 'muss ein Zahlenpaar [x, y] sein, war {v}',
    'must be one of {code}, got {v}': 'muss eines von {code} sein, war {v}',
    'must be one of the known systems {code}, got {v}':
      'muss eines der bekannten Systeme {code} sein, war {v}',
    'must be paint or erase, got {v}': 'muss paint oder erase sein, war {v}',
    'must be true or false, got {v}': 'muss true oder false sein, war {v}',
    'must be text, got {v}': 'muss Text sein, war {v}',
    'must be at most {a} characters, got {group}': 'darf höchstens {a} Zeichen lang sein, war {group}',
    'must be 1 or 2 (the scenario format), got {v}': 'muss 1 oder 2 sein (das Szenarioformat), war {v}',
    'must be a list of keyframes, got {v}': 'muss eine Liste von Keyframes sein, war {v}',
    'must hold {a} to {b} keyframes, got {v}': 'muss {a} bis {b} Keyframes enthalten, war {v}',
    'must be an object {code}, got {v}': 'muss ein Objekt {code} sein, war {v}',
    "must be an object of {code}'s parameters, got {v}":
      'muss ein Objekt der Parameter von {code} sein, war {v}',
    'must be a whole timestep from 0 to N = {n}, got {v}':
      'muss ein ganzzahliger Zeitschritt von 0 bis N = {n} sein, war {v}',
    'must be a whole timestep from 0 to the number of steps, got {v}':
      'muss ein ganzzahliger Zeitschritt von 0 bis zur Zahl der Schritte sein, war {v}',
    'must be a whole body index from 0 to {a} ({code} has {n} bodies), got {v}':
      'muss ein ganzzahliger Körperindex von 0 bis {a} sein ({code} hat {n} Körper), war {v}',
    'must be a whole body index from 0 to {a} ({code} has {n} body), got {v}':
      'muss ein ganzzahliger Körperindex von 0 bis {a} sein ({code} hat {n} Körper), war {v}',
    'must be a whole body index from 0, got {v}': 'muss ein ganzzahliger Körperindex ab 0 sein, war {v}',
    'is not a scenario field (known: {code})': 'ist kein Feld eines Szenarios (bekannt: {code})',
    'is not a field of {code} (known: {code2})': 'ist kein Feld von {code} (bekannt: {code2})',
    'is not a keyframe field (known: {code})': 'ist kein Feld eines Keyframes (bekannt: {code})',
    'is not a parameter of the system {code} (known: {code2})':
      'ist kein Parameter des Systems {code} (bekannt: {code2})',
    'is a parameter in version 2: write it as params.{code}':
      'ist in Version 2 ein Parameter: als params.{code} schreiben',
    'could not be compiled for {code}: {e}': 'ließ sich für {code} nicht aufbauen: {e}',
    'has {group} more problems (not listed)': 'hat {group} weitere Probleme (nicht aufgeführt)',
    '(and {group} more)': '(und {group} weitere)',
    '{v} million': '{v} Millionen',
    '{t}… ({group} characters)': '{t}… ({group} Zeichen)',
    'is not used by {code} (its keyframes address bodies, not images)':
      'wird von {code} nicht verwendet (seine Keyframes meinen Körper, keine Bilder)',
    'is not used by {code} (its keyframes address bodies, not shapes)':
      'wird von {code} nicht verwendet (seine Keyframes meinen Körper, keine Formen)',
    'must be a list of brush strokes, got {v}': 'muss eine Liste von Pinselstrichen sein, war {v}',
    'may hold at most {a} brush strokes, got {group}':
      'darf höchstens {a} Pinselstriche enthalten, war {group}',
    'must be a brush radius from {a} to {b} m, got {v}':
      'muss ein Pinselradius von {a} bis {b} m sein, war {v}',
    'must be a list of offsets [dx, dy, …] (at least one pair), got {v}':
      'muss eine Liste von Versätzen [dx, dy, …] sein (mindestens ein Paar), war {v}',
    'make more than {group} brush points on one target; fewer or shorter strokes':
      'ergeben mehr als {group} Pinselpunkte auf einem Ziel; weniger oder kürzere Striche',
    "must be an offset from the target's position of at most {a} m, got {v}":
      'muss ein Versatz von höchstens {a} m von der Position des Ziels sein, war {v}',
    // A bouncing ball that would start inside a solid (bounce.ts bounceStartProblems)
    'is inside the floor (y = {y}, below the floor at y = {f}): the ball would fall through it; start it at or above the floor':
      'liegt im Boden (y = {y}, unter dem Boden bei y = {f}): der Ball fiele hindurch; ihn auf oder über dem Boden starten',
    'is at y = {f}, above the start (y = {y}): the ball would start inside the floor and fall through it; keep the floor at or below the start':
      'liegt bei y = {f}, über dem Start (y = {y}): der Ball startete im Boden und fiele hindurch; den Boden auf oder unter dem Start lassen',
    'is inside the ledge (x = {x}, y = {y}; the block spans x = {a} to {b} up to y = {h}): the ball would fly through it; start it outside, e.g. on top at y = {t}':
      'liegt im Sims (x = {x}, y = {y}; der Block reicht von x = {a} bis {b} und bis y = {h}): der Ball flöge hindurch; ihn außerhalb starten, etwa oben bei y = {t}',
    "puts the ledge's block (x = {a} to {b}, up to y = {h}) around the start ({x}, {y}): the ball would fly through it; keep the start outside the block":
      'legt den Block des Simses (x = {a} bis {b}, bis y = {h}) um den Start ({x}, {y}): der Ball flöge hindurch; den Start außerhalb des Blocks lassen',
    "is beyond the left wall (x = {x}, the wall at x = {w}): the ball would fly through it; start it to the wall's right":
      'liegt jenseits der linken Wand (x = {x}, die Wand bei x = {w}): der Ball flöge hindurch; ihn rechts der Wand starten',
    'is at x = {w}, right of the start (x = {x}): the ball would start beyond the wall; keep the left wall left of the start':
      'liegt bei x = {w}, rechts vom Start (x = {x}): der Ball startete jenseits der Wand; die linke Wand links vom Start lassen',
    "is beyond the right wall (x = {x}, the wall at x = {w}): the ball would fly through it; start it to the wall's left":
      'liegt jenseits der rechten Wand (x = {x}, die Wand bei x = {w}): der Ball flöge hindurch; ihn links der Wand starten',
    'is at x = {w}, left of the start (x = {x}): the ball would start beyond the wall; keep the right wall right of the start':
      'liegt bei x = {w}, links vom Start (x = {x}): der Ball startete jenseits der Wand; die rechte Wand rechts vom Start lassen',
    // A keyframe on a particle no control moves (problemShape.ts keyframeWarnings; keyframePanel.ts)
    'Warning: {m}.': 'Warnung: {m}.',
    'keyframe {k} is on particle {b}, which is pinned at the start position: no control moves it, so its target is met only where the particle already is; key another particle':
      'Keyframe {k} liegt auf Teilchen {b}, das an der Startposition festgehalten ist: keine Steuerung bewegt es, sein Ziel wird also nur dort erreicht, wo das Teilchen schon ist; ein anderes Teilchen wählen',
    "keyframe {k} is on particle {b}, which the hand holds: it goes where the hand's control puts it, so this keyframe asks the hand itself to be there":
      'Keyframe {k} liegt auf Teilchen {b}, das die Hand hält: es geht dorthin, wohin die Steuerung der Hand es bringt; dieser Keyframe verlangt also, dass die Hand selbst dort ist',
    // A run too large for the page (problemShape.ts runSizeProblem, a system's sizeProblem, the gradient's cost)
    'makes one evaluation update {group} state values ({groupM} per step × {groupS} states), above the limit of {groupL} that keeps one evaluation short enough for the solver to answer: fewer steps or fewer bodies':
      'lässt eine Auswertung {group} Zustandswerte aktualisieren ({groupM} je Schritt × {groupS} Zustände), über dem Limit von {groupL}, das eine Auswertung kurz genug hält, damit der Löser antwortet: weniger Schritte oder weniger Körper',
    'makes a run of {t} (the trajectory {a}, {n} vectors of {groupM} controls for {code} and the run {b}), above the limit of {l} a run may take: fewer steps, fewer controls{more}':
      'ergibt einen Lauf von {t} (die Trajektorie {a}, {n} Vektoren von {groupM} Steuergrößen für {code} und den Lauf {b}), über dem Limit von {l} für einen Lauf: weniger Schritte, weniger Steuergrößen{more}',
    'makes a run of {t} (the trajectory {a}, {n} vectors of {groupM} controls for {code} and the run {b}), above the limit of {l} a run may take: fewer steps, fewer controls':
      'ergibt einen Lauf von {t} (die Trajektorie {a}, {n} Vektoren von {groupM} Steuergrößen für {code} und den Lauf {b}), über dem Limit von {l} für einen Lauf: weniger Schritte, weniger Steuergrößen',
    ', or an optimizer with fewer vectors (gd keeps {n})':
      ', oder ein Optimierer mit weniger Vektoren (gd hält {n})',
    "needs about {groupA} (the trajectory of {s} steps on the {n} × {m} grid and the optimizer's vectors of {groupC} controls), above the {groupL} a smoke run may take: fewer steps, fewer cells or a coarser control mode":
      'braucht etwa {groupA} (die Trajektorie von {s} Schritten auf dem {n} × {m}-Gitter und die Vektoren des Optimierers mit {groupC} Steuergrößen), über den {groupL}, die ein Rauchlauf belegen darf: weniger Schritte, weniger Zellen oder eine gröbere Steuerungsart',
    "is '{code}' ({how}), which costs one pass per control: N × controls = {c} exceeds {l}; choose adjoint or auto":
      "ist '{code}' ({how}), was einen Durchlauf je Steuergröße kostet: N × Steuergrößen = {c} übersteigt {l}; adjoint oder auto wählen",
    // The rope's explicit Euler (rope.ts ropeStabilityWarning) and its remedies
    'Explicit Euler is unstable on this rope: a small disturbance can grow {g} a step (a bound over every motion of the chain). {how} (Symplectic Euler is stable at this dt: its dt·ω_max/2 is {s}.)':
      'Der explizite Euler ist auf diesem Seil instabil: eine kleine Störung kann je Schritt {g} wachsen (eine Schranke über jede Bewegung der Kette). {how} (Der symplektische Euler ist bei diesem dt stabil: sein dt·ω_max/2 ist {s}.)',
    'Explicit Euler is unstable on this rope: a small disturbance can grow {g} a step (a bound over every motion of the chain). {how} (Symplectic Euler too needs a smaller dt here: its dt·ω_max/2 is {s}.)':
      'Der explizite Euler ist auf diesem Seil instabil: eine kleine Störung kann je Schritt {g} wachsen (eine Schranke über jede Bewegung der Kette). {how} (Auch der symplektische Euler braucht hier ein kleineres dt: sein dt·ω_max/2 ist {s}.)',
    'Switch to symplectic Euler, or lower dt to at most {v} s.':
      'Zum symplektischen Euler wechseln oder dt auf höchstens {v} s senken.',
    'Use dt = {v} s': 'dt = {v} s nehmen',
    // The link's and a file's own refusals (urlState.ts)
    'not JSON ({e})': 'kein JSON ({e})',
    'it nests lists or objects deeper than {n} levels; a scenario needs 3':
      'es schachtelt Listen oder Objekte tiefer als {n} Ebenen; ein Szenario braucht 3',
    'the link is {a} long; a link may be at most {b} (a scenario of at most {c}, as a file, percent-encoded)':
      'der Link ist {a} lang; ein Link darf höchstens {b} lang sein (ein Szenario von höchstens {c} als Datei, prozentkodiert)',
    'the link’s scenario is {a} (decoded); a scenario may be at most {b}, as a file':
      'das Szenario des Links hat {a} (dekodiert); ein Szenario darf als Datei höchstens {b} haben',
    '{file} is empty: a scenario file holds one JSON object.':
      '{file} ist leer: eine Szenariodatei enthält ein JSON-Objekt.',
    '{file} is {a}: a scenario file may be at most {b} (a real one is a few kB).':
      '{file} hat {a}: eine Szenariodatei darf höchstens {b} haben (eine echte hat wenige kB).',
    // The saved figure's legend: the current arc, and a scene's solids ('floor, walls and ledge')
    'current arc, iteration {i}': 'aktuelle Bahn, Iteration {i}',
    '{list} and ledge': '{list} und Sims',
    '{list} and walls': '{list} und Wände',
    '{list} and left wall': '{list} und linke Wand',
    '{list} and right wall': '{list} und rechte Wand',
    // The discontinuity lab's sentences (labText.ts): a sentence's parts are translated in turn
    'φ jumps up by {v} {where}.': 'φ springt um {v} nach oben, {where}.',
    'φ drops by {v} {where}.': 'φ fällt um {v}, {where}.',
    'φ has a kink {where}: its slope changes from {a} to {b}.':
      'φ hat einen Knick, {where}: seine Steigung ändert sich von {a} auf {b}.',
    'The contacts change {where}, but φ does not notice.':
      'Die Kontakte wechseln, {where}, aber φ merkt es nicht.',
    'The contact count changes {where}, but φ does not notice (a grazing contact).':
      'Die Zahl der Kontakte ändert sich, {where}, aber φ merkt es nicht (ein streifender Kontakt).',
    'at s = {s} where a bounce moves from one step to the next ({n} contact on both sides)':
      'bei s = {s}, wo ein Aufprall von einem Schritt in den nächsten wandert ({n} Kontakt auf beiden Seiten)',
    'at s = {s} where a bounce moves from one step to the next ({n} contacts on both sides)':
      'bei s = {s}, wo ein Aufprall von einem Schritt in den nächsten wandert ({n} Kontakte auf beiden Seiten)',
    'at s = {s} where {what} ({a} → {b} contacts)': 'bei s = {s}, wo {what} ({a} → {b} Kontakte)',
    '{n} bounces appear': '{n} Aufpraller entstehen',
    '{n} bounces disappear': '{n} Aufpraller verschwinden',
    'And {n} more contact change (marked on the chart).':
      'Und {n} weiterer Kontaktwechsel (im Diagramm markiert).',
    'And {n} more contact changes (marked on the chart).':
      'Und {n} weitere Kontaktwechsel (im Diagramm markiert).',
    'The adjoint and the forward slope disagree at {a} of {m} samples: two derivatives of the same simulation must agree, so one of them is wrong.':
      'Die adjungierte und die Vorwärtssteigung weichen an {a} von {m} Stellen voneinander ab: zwei Ableitungen derselben Simulation müssen übereinstimmen, also ist eine von ihnen falsch.',
    'The adjoint disagrees with finite differences away from jumps (at {a} of {m} samples, by up to {p} %): the naive contact gradient is the derivative of a different simulation. Here finite differences are of the bouncing motion itself (time of impact, the dash-dotted φ); switch the contact handling to time of impact and the three slopes agree.':
      'Die adjungierte Steigung weicht abseits der Sprünge von den finiten Differenzen ab (an {a} von {m} Stellen, um bis zu {p} %): der naive Kontaktgradient ist die Ableitung einer anderen Simulation. Hier gelten die finiten Differenzen der springenden Bewegung selbst (Aufprallzeitpunkt, das strichpunktierte φ); die Kontaktbehandlung auf Aufprallzeitpunkt stellen, und die drei Steigungen stimmen überein.',
    'Adjoint and forward agree with each other but not with finite differences at {a} of {m} samples (by up to {p} %), away from any contact change: a real disagreement.':
      'Adjungierte und Vorwärtssteigung stimmen miteinander überein, aber an {a} von {m} Stellen nicht mit den finiten Differenzen (um bis zu {p} %), abseits jedes Kontaktwechsels: eine echte Abweichung.',
    'At {n} sample (×) the finite-difference stencil straddles a contact change: there finite differences measure the jump, not a slope.':
      'An {n} Stelle (×) überspannt die Differenzenschablone einen Kontaktwechsel: dort messen die finiten Differenzen den Sprung, keine Steigung.',
    'At {n} samples (×) the finite-difference stencil straddles a contact change: there finite differences measure the jump, not a slope.':
      'An {n} Stellen (×) überspannt die Differenzenschablone einen Kontaktwechsel: dort messen die finiten Differenzen den Sprung, keine Steigung.',
    "At {n} sample finite differences differ from the adjoint by no more than their own truncation error (with steps h and 2h they differ from each other by as much): near a stationary point the slope is tiny and finite differences' h² error is not; the adjoint is right there.":
      'An {n} Stelle weichen die finiten Differenzen von der adjungierten Steigung nicht mehr ab als um ihren eigenen Abbruchfehler (mit den Schritten h und 2h weichen sie ebenso stark voneinander ab): nahe einem stationären Punkt ist die Steigung winzig, der h²-Fehler der finiten Differenzen nicht; die adjungierte Steigung ist dort richtig.',
    "At {n} samples finite differences differ from the adjoint by no more than their own truncation error (with steps h and 2h they differ from each other by as much): near a stationary point the slope is tiny and finite differences' h² error is not; the adjoint is right there.":
      'An {n} Stellen weichen die finiten Differenzen von der adjungierten Steigung nicht mehr ab als um ihren eigenen Abbruchfehler (mit den Schritten h und 2h weichen sie ebenso stark voneinander ab): nahe einem stationären Punkt ist die Steigung winzig, der h²-Fehler der finiten Differenzen nicht; die adjungierte Steigung ist dort richtig.',
    'Away from the marks, the three slopes agree on this stretch (largest relative difference {v}): the gradient is right here.':
      'Abseits der Markierungen stimmen die drei Steigungen auf diesem Stück überein (größte relative Abweichung {v}): der Gradient ist hier richtig.',
    'The three slopes agree on this stretch (largest relative difference {v}): the gradient is right here.':
      'Die drei Steigungen stimmen auf diesem Stück überein (größte relative Abweichung {v}): der Gradient ist hier richtig.',
    'φ on the line {along}, {n} samples over s ∈ [{a}, {b}]; contact changes located to ±{t} in s; {count} model steps.':
      'φ auf der Geraden {along}, {n} Stellen über s ∈ [{a}; {b}]; Kontaktwechsel auf ±{t} in s geortet; {count} Modellschritte.',
    'φ on the line {along}, {n} samples over s ∈ [{a}, {b}]; {count} model steps.':
      'φ auf der Geraden {along}, {n} Stellen über s ∈ [{a}; {b}]; {count} Modellschritte.',
    'along the gradient through iteration {i} (s > 0 goes uphill)':
      'entlang des Gradienten durch Iteration {i} (s > 0 geht bergauf)',
    'along the gradient through iteration {i} (s > 0 goes uphill; a gradient step of α = {a} lands at s = {s})':
      'entlang des Gradienten durch Iteration {i} (s > 0 geht bergauf; ein Gradientenschritt mit α = {a} landet bei s = {s})',
    'along {c} alone through iteration {i}': 'nur entlang {c} durch Iteration {i}',
    'along {c} alone through iteration {i} (the gradient is zero here)':
      'nur entlang {c} durch Iteration {i} (der Gradient ist hier null)',
    's = change of {c}': 's = Änderung von {c}',
    '{n}: next step': '{n}: nächster Schritt',
    '{c} alone': 'nur {c}',
    'control {j}': 'Steuergröße {j}',
    'Enter a control number from 1 to {n}.': 'Eine Nummer der Steuergröße von 1 bis {n} eingeben.',
    'range × {z}': 'Bereich × {z}',
    '{label}: dφ/ds = %{customdata:.8g}<extra></extra>': '{label}: dφ/ds = %{customdata:.8g}<extra></extra>',
    'the current iterate (iteration {i}): φ = %{y:.8g}<extra></extra>':
      'die aktuelle Iterierte (Iteration {i}): φ = %{y:.8g}<extra></extra>',
    // The smoke's field view and its subtitle
    'Keyframes and cost': 'Keyframes und Rechenzeit',
    'Keyframe {i} (step {k}): RMS miss {v}': 'Keyframe {i} (Schritt {k}): RMS-Abweichung {v}',
    '{count} controls': '{count} Steuergrößen',
    '{v} ms per value + gradient (adjoint)': '{v} ms je Wert + Gradient (adjungiert)',
    'Smoke density at step {k} of {n} on the {a} × {b} grid, the targets outlined; press and drag, or use the arrow keys, to move the selected target':
      'Rauchdichte bei Schritt {k} von {n} auf dem {a} × {b}-Gitter, die Ziele umrandet; drücken und ziehen oder die Pfeiltasten nehmen, um das gewählte Ziel zu verschieben',
    'Smoke density at step {k} of {n} on the {a} × {b} grid, the targets outlined; press and drag to paint the selected target, or move the brush with the arrow keys and press Space to paint':
      'Rauchdichte bei Schritt {k} von {n} auf dem {a} × {b}-Gitter, die Ziele umrandet; drücken und ziehen, um das gewählte Ziel zu bemalen, oder den Pinsel mit den Pfeiltasten bewegen und zum Malen die Leertaste drücken',
    'Smoke density at step {k} of {n} on the {a} × {b} grid, the targets outlined; press and drag to erase the selected target, or move the brush with the arrow keys and press Space to erase':
      'Rauchdichte bei Schritt {k} von {n} auf dem {a} × {b}-Gitter, die Ziele umrandet; drücken und ziehen, um vom gewählten Ziel zu radieren, oder den Pinsel mit den Pfeiltasten bewegen und zum Radieren die Leertaste drücken',
    'This target holds {n} strokes, the most it may: undo some, or clear the painting.':
      'Dieses Ziel hat {n} Striche, so viele, wie es darf: einige rückgängig machen oder die Bemalung löschen.',
    'This target holds {count} brush points, the most it may: undo some strokes, or clear the painting.':
      'Dieses Ziel hat {count} Pinselpunkte, so viele, wie es darf: einige Striche rückgängig machen oder die Bemalung löschen.',
    'L-BFGS chooses the throw so the smoke is at the target at step {k}. Drag the target.':
      'L-BFGS wählt den Anfangsstoß so, dass der Rauch bei Schritt {k} am Ziel ist. Ziehen Sie das Ziel.',
    'Letter {c}': 'Buchstabe {c}',
    // The settings' run-time words: a pair's component, the gradient check's parts (readout.ts)
    '{help} (x component)': '{help} (x-Komponente)',
    '{help} (y component)': '{help} (y-Komponente)',
    '{how} · {t} per value + gradient': '{how} · {t} je Wert + Gradient',
    'forward sensitivities {v}': 'Vorwärtssensitivitäten {v}',
    'adjoint {v}': 'adjungiert {v}',
    'finite differences {v}': 'finite Differenzen {v}',
    'forward sensitivities {v} (along one direction)': 'Vorwärtssensitivitäten {v} (entlang einer Richtung)',
    'adjoint {v} (along one direction)': 'adjungiert {v} (entlang einer Richtung)',
    'finite differences {v} (along one direction)': 'finite Differenzen {v} (entlang einer Richtung)',
    '{v} along one direction': '{v} entlang einer Richtung',
    'check: {list}': 'Prüfung: {list}',
    'check: {list}: {why}': 'Prüfung: {list}: {why}',
    'check: {names} agrees (difference {values}). But {others} differs ({diffs}): {why}.':
      'Prüfung: {names} stimmt überein (Abweichung {values}). Aber {others} weicht ab ({diffs}): {why}.',
    'check: {names} agree (difference {values}). But {others} differs ({diffs}): {why}.':
      'Prüfung: {names} stimmen überein (Abweichung {values}). Aber {others} weicht ab ({diffs}): {why}.',
    'check: {names} agrees (difference {values}). But {others} differ ({diffs}): {why}.':
      'Prüfung: {names} stimmt überein (Abweichung {values}). Aber {others} weichen ab ({diffs}): {why}.',
    'check: {others} differs ({diffs}): {why}.': 'Prüfung: {others} weicht ab ({diffs}): {why}.',
    'check: {others} differ ({diffs}): {why}.': 'Prüfung: {others} weichen ab ({diffs}): {why}.',
    // The lesson's worked prose with numbers (lessonPanel.ts)
    'wind w = ({a}, {b}) m/s': 'Wind w = ({a}; {b}) m/s',
    'Time runs in N = {n} steps of {params}. One step of the model (explicit Euler: the position moves with the <em>old</em> velocity):':
      'Die Zeit läuft in N = {n} Schritten zu {params}. Ein Schritt des Modells (explizites Euler-Verfahren: der Ort bewegt sich mit der <em>alten</em> Geschwindigkeit):',
    'Step i = {i} of this iterate, with its numbers:': 'Schritt i = {i} dieser Iterierten, mit ihren Zahlen:',
    'The acceleration during that step (m/s²): gravity, drag at |v − w| = {v} m/s:':
      'Die Beschleunigung während dieses Schritts (m/s²): Schwerkraft, Luftwiderstand bei |v − w| = {v} m/s:',
    'The acceleration during that step (m/s²): gravity, drag at |v − w| = {v} m/s and the god force:':
      'Die Beschleunigung während dieses Schritts (m/s²): Schwerkraft, Luftwiderstand bei |v − w| = {v} m/s und die Gotteskraft:',
    'The dots of the arc are numbered i = 0 … {n}.': 'Die Punkte der Bahn sind nummeriert, i = 0 … {n}.',
    'The dots of the arc are numbered i = 0 … {n} (every few steps when N is large).':
      'Die Punkte der Bahn sind nummeriert, i = 0 … {n} (bei großem N nur alle paar Schritte).',
    'Besides u holds a <strong>god force</strong> a<sub>i</sub> (an acceleration in m/s²) for every step i = 0 … {n}: it alters the simulation as it runs, x<sub>i+1</sub> = S<sub>i</sub>(x<sub>i</sub>, a<sub>i</sub>). The <strong>purple arrows</strong> are these forces (highlighted now). In all, u has {m} numbers.':
      'Außerdem enthält u eine <strong>Gotteskraft</strong> a<sub>i</sub> (eine Beschleunigung in m/s²) für jeden Schritt i = 0 … {n}: sie verändert die Simulation, während sie läuft, x<sub>i+1</sub> = S<sub>i</sub>(x<sub>i</sub>, a<sub>i</sub>). Die <strong>violetten Pfeile</strong> sind diese Kräfte (jetzt hervorgehoben). Insgesamt hat u {m} Zahlen.',
    'Here u holds a <strong>god force</strong> a<sub>i</sub> (an acceleration in m/s²) for every step i = 0 … {n}: it alters the simulation as it runs, x<sub>i+1</sub> = S<sub>i</sub>(x<sub>i</sub>, a<sub>i</sub>). The <strong>purple arrows</strong> are these forces (highlighted now). In all, u has {m} numbers.':
      'Hier enthält u eine <strong>Gotteskraft</strong> a<sub>i</sub> (eine Beschleunigung in m/s²) für jeden Schritt i = 0 … {n}: sie verändert die Simulation, während sie läuft, x<sub>i+1</sub> = S<sub>i</sub>(x<sub>i</sub>, a<sub>i</sub>). Die <strong>violetten Pfeile</strong> sind diese Kräfte (jetzt hervorgehoben). Insgesamt hat u {m} Zahlen.',
    'The goal: be at the target (x̂, ŷ) at step k = {k}. Lower is better; 0 means the ball is there.':
      'Das Ziel: bei Schritt k = {k} am Ziel (x̂, ŷ) sein. Kleiner ist besser; 0 heißt, der Ball ist dort.',
    '… and {n} more keyframes, adding {v}.': '… und {n} weitere Keyframes, die {v} beitragen.',
    'Shown for u = {u} and timestep i = {i}. The start:':
      'Gezeigt für u = {u} und den Zeitschritt i = {i}. Der Anfang:',
    'Shown for u = {u} (2 of the {n} controls: {names}) and timestep i = {i}. The start:':
      'Gezeigt für u = {u} (2 der {n} Steuergrößen: {names}) und den Zeitschritt i = {i}. Der Anfang:',
    'One step’s Jacobian at x<sub>{i}</sub>:': 'Die Jacobi-Matrix eines Schritts bei x<sub>{i}</sub>:',
    'One step’s Jacobian at x<sub>{i}</sub>, its velocity block I + Δt D holding the drag derivative D = −c(|r| I + r rᵀ/|r|):':
      'Die Jacobi-Matrix eines Schritts bei x<sub>{i}</sub>; ihr Geschwindigkeitsblock I + Δt D enthält die Ableitung des Luftwiderstands D = −c(|r| I + r rᵀ/|r|):',
    'with r = v<sub>{i}</sub> − w = ({a}, {b}) m/s, |r| = {r} m/s, c = {c} /m.':
      'mit r = v<sub>{i}</sub> − w = ({a}; {b}) m/s, |r| = {r} m/s, c = {c} /m.',
    '∂x<sub>{i}</sub>/∂u = 0 here: these controls act at other steps.':
      '∂x<sub>{i}</sub>/∂u = 0 hier: diese Steuergrößen wirken bei anderen Schritten.',
    '∂x<sub>{i}</sub>/∂u = 0 here: u acts only through x₀.':
      '∂x<sub>{i}</sub>/∂u = 0 hier: u wirkt nur über x₀.',
    'Fixed-step gradient descent with α = {a}:': 'Gradientenabstieg mit fester Schrittweite α = {a}:',
    'Fixed-step gradient descent with α = {a} (shown for {names}, 2 of the {n} controls):':
      'Gradientenabstieg mit fester Schrittweite α = {a} (gezeigt für {names}, 2 der {n} Steuergrößen):',
    'That is u at iteration {n}.': 'Das ist u bei Iteration {n}.',
    'The lecture moves u by u ← u − α∇φ. This run uses <strong>{name}</strong>, which chooses its own step from the same gradient.':
      'Die Vorlesung bewegt u mit u ← u − α∇φ. Dieser Lauf nimmt das Verfahren <strong>{name}</strong>, das seinen Schritt selbst aus demselben Gradienten wählt.',
    'The lecture moves u by u ← u − α∇φ. This run uses <strong>{name}</strong>, which chooses its own step from the same gradient (shown for {names}, 2 of the {n} controls).':
      'Die Vorlesung bewegt u mit u ← u − α∇φ. Dieser Lauf nimmt das Verfahren <strong>{name}</strong>, das seinen Schritt selbst aus demselben Gradienten wählt (gezeigt für {names}, 2 der {n} Steuergrößen).',
    'Its last step, iteration {a} → {b}:': 'Sein letzter Schritt, Iteration {a} → {b}:',
    'Why α = {a} oscillates': 'Warum α = {a} schwingt',
    'Why α = {a} diverges': 'Warum α = {a} divergiert',
    'Why α = {a} converges smoothly': 'Warum α = {a} glatt konvergiert',
    'Near the answer φ is a bowl with curvature (Hessian) 2JᵀJ, and one fixed step multiplies the error by 1 − α λ for each eigenvalue λ. Its largest here is λ<sub>max</sub> = {l}, so the step is stable only below':
      'Nahe der Lösung ist φ eine Schüssel mit der Krümmung (Hesse-Matrix) 2JᵀJ, und ein fester Schritt multipliziert den Fehler für jeden Eigenwert λ mit 1 − α λ. Der größte ist hier λ<sub>max</sub> = {l}, also ist der Schritt nur stabil unterhalb von',
    'That factor is negative, so every step <strong>overshoots</strong> the answer and the gradient changes sign each iteration: the iterates oscillate. Since |{f}| &lt; 1 they still converge, the error shrinking by that factor per step.':
      'Dieser Faktor ist negativ, also <strong>schießt</strong> jeder Schritt über die Lösung <strong>hinaus</strong>, und der Gradient wechselt in jeder Iteration das Vorzeichen: die Iterierten schwingen. Da |{f}| &lt; 1, konvergieren sie trotzdem, und der Fehler schrumpft je Schritt um diesen Faktor.',
    'That factor is between 0 and 1: each step lands short of the answer, without overshooting, and the error shrinks by {f} per step.':
      'Dieser Faktor liegt zwischen 0 und 1: jeder Schritt landet vor der Lösung, ohne überzuschießen, und der Fehler schrumpft je Schritt um den Faktor {f}.',
    'iteration {a} → {b}: it lies on the re-simulated arc (largest gap {g} m): the model is linear in u, so the first-order prediction is exact':
      'Iteration {a} → {b}: sie liegt auf der neu simulierten Bahn (größter Abstand {g} m): das Modell ist linear in u, die Vorhersage erster Ordnung ist also exakt',
    'iteration {a} → {b}: up to {g} m from the re-simulated arc: the model is nonlinear in u ({why}), and the sensitivities only linearize it':
      'Iteration {a} → {b}: bis zu {g} m von der neu simulierten Bahn entfernt: das Modell ist nichtlinear in u ({why}), und die Sensitivitäten linearisieren es nur',
    'iterations 0–{n} of this run, each in its colour (the first 12 are kept; Reset starts a new run)':
      'Iterationen 0–{n} dieses Laufs, jede in ihrer Farbe (die ersten 12 bleiben; Zurücksetzen beginnt einen neuen Lauf)',
    'The worked numbers are the lecture’s point mass. The {system} follows the same four steps — discretize into x_{i+1} = S(x_i, u_i), add god forces, write the objective, differentiate it — with its own S; docs/model.md describes it. Choose the point mass in the system menu to see every number.':
      'Die ausgerechneten Zahlen gehören zum Massenpunkt der Vorlesung. Das Modell „{system}“ folgt denselben vier Schritten — zu x_{i+1} = S(x_i, u_i) diskretisieren, Gotteskräfte hinzufügen, die Zielfunktion aufschreiben, sie ableiten — mit seinem eigenen S; docs/model.md beschreibt es. Den Massenpunkt im Systemmenü wählen, um jede Zahl zu sehen.',
    // The iteration limit's banner (readout.ts limitText): its sentences are parts translated in turn.
    'Stopped at the limit of {n} iterations, not converged (φ = {phi}). {rest}':
      'Am Limit von {n} Iterationen angehalten, nicht konvergiert (φ = {phi}). {rest}',
    'It is still falling slowly: φ went from {a} to {b} over {last} ({p} %). {rest}':
      'Es fällt noch langsam: φ sank über {last} von {a} auf {b} ({p} %). {rest}',
    'The keyframes are on {n} different bodies ({list}), which reach their targets only together: where those targets pull against each other each step gains little, and the best may be a compromise the method approaches slowly. Raise the iteration limit in Settings to go on, or move a keyframe.':
      'Die Keyframes liegen auf {n} verschiedenen Körpern ({list}), die ihre Ziele nur gemeinsam erreichen: wo diese Ziele gegeneinander ziehen, gewinnt jeder Schritt wenig, und das Beste ist vielleicht ein Kompromiss, dem sich das Verfahren langsam nähert. Das Iterationslimit in den Einstellungen erhöhen, um weiterzumachen, oder einen Keyframe verschieben.',
    'Not converged in {n} iterations: {a} and {b} pull against each other.':
      'Nach {n} Iterationen nicht konvergiert: {a} und {b} ziehen gegeneinander.',
    'Not converged in {n} iterations: keyframes on {count} bodies pull against each other.':
      'Nach {n} Iterationen nicht konvergiert: Keyframes auf {count} Körpern ziehen gegeneinander.',
    'Not converged in {n} iterations, φ still falling: raise the limit in Settings.':
      'Nach {n} Iterationen nicht konvergiert, φ fällt noch: das Limit in den Einstellungen erhöhen.',
    'Not converged in {n} iterations: raise the limit in Settings, or move a keyframe.':
      'Nach {n} Iterationen nicht konvergiert: das Limit in den Einstellungen erhöhen oder einen Keyframe verschieben.',
    'the last {n} iterations': 'die letzten {n} Iterationen',
    // Run-time sentences with numbers (the worker's and the views')
    'miss {d} m': 'Abweichung {d} m',
    'cup between the ledge and the right wall, {w} m wide and {d} m deep<extra></extra>':
      'Becher zwischen Sims und rechter Wand, {w} m breit und {d} m tief<extra></extra>',
    'cup between the ledge and the left wall, {w} m wide and {d} m deep<extra></extra>':
      'Becher zwischen Sims und linker Wand, {w} m breit und {d} m tief<extra></extra>',
    'step {k}': 'Schritt {k}',
    'step {a} · limit {b}': 'Schrittweite {a} · Grenze {b}',
    'Limit {a}: for fixed-step GD only': 'Grenze {a}: nur für GD mit fester Schrittweite',
    'step {k} of {n} · t = {t} s': 'Schritt {k} von {n} · t = {t} s',
    '#{i} · particle {p} of {n} (tip)': '#{i} · Teilchen {p} von {n} (Spitze)',
    '#{i} · particle {p} of {n}': '#{i} · Teilchen {p} von {n}',
    '{n} (the best kept; diverged at {i})': '{n} (die beste behalten; divergiert bei {i})',
    'fixed-step GD · measured {n} it/s · step {a} ≤ stability limit {b}':
      'GD mit fester Schrittweite · gemessen {n} It./s · Schrittweite {a} ≤ Stabilitätsgrenze {b}',
    'fixed-step GD · measured {n} it/s · step {a} > stability limit {b}':
      'GD mit fester Schrittweite · gemessen {n} It./s · Schrittweite {a} > Stabilitätsgrenze {b}',
    '{how} · measured {n} it/s': '{how} · gemessen {n} It./s',
    'Stopped: converged at iteration {i} to a compromise (the effort term {e} outweighs the keyframe misses {m}: lower the effort weight to hit them closer): {why}':
      'Angehalten: bei Iteration {i} zu einem Kompromiss konvergiert (der Aufwandsterm {e} überwiegt die Abweichungen an den Keyframes {m}: das Aufwandsgewicht senken, um sie genauer zu treffen): {why}',
    'Stopped: converged at iteration {i}: the goal is met (objective {v})':
      'Angehalten: bei Iteration {i} konvergiert: das Ziel ist erreicht (Zielfunktion {v})',
    'Stopped: converged at iteration {i}: the gradient vanished (objective {v})':
      'Angehalten: bei Iteration {i} konvergiert: der Gradient verschwand (Zielfunktion {v})',
    'Stopped: diverged at iteration {i}: the objective grew from {a} to {b}; kept the best iterate, iteration {j} (objective {v})':
      'Angehalten: bei Iteration {i} divergiert: die Zielfunktion wuchs von {a} auf {b}; die beste Iterierte behalten, Iteration {j} (Zielfunktion {v})',
    'Stopped: {why}': 'Angehalten: {why}',
    'the gradient vanished with objective {v}': 'der Gradient verschwand bei Zielfunktion {v}',
    'Gauss-Newton stalled ({n} damped steps, up to mu = {mu}, none lowered the objective {v})':
      'Gauß-Newton kam nicht weiter ({n} gedämpfte Schritte, bis mu = {mu}, keiner senkte die Zielfunktion {v})',
    'reached the limit of {n} iterations': 'das Limit von {n} Iterationen erreicht',
    'reached the limit of 1 iteration': 'das Limit von 1 Iteration erreicht',
    'The optimization diverged at iteration {i}: the objective grew from {a} to {b}; kept the best iterate, iteration {j} (objective {v}). The step size {s} is above this problem’s stability limit {l}: lower it, or press Reset.':
      'Die Optimierung divergierte bei Iteration {i}: die Zielfunktion wuchs von {a} auf {b}; die beste Iterierte behalten, Iteration {j} (Zielfunktion {v}). Die Schrittweite {s} liegt über der Stabilitätsgrenze {l} dieses Problems: senken Sie sie oder drücken Sie Zurücksetzen.',
    'Use step {s} (half the limit) and start again':
      'Schrittweite {s} nehmen (die halbe Grenze) und neu beginnen',
    'Use step {s} (half the limit) and start again. Proposed for fixed-step GD: half the stability limit 2/λmax = {l} (smooth convergence, no overshoot).':
      'Schrittweite {s} nehmen (die halbe Grenze) und neu beginnen. Vorschlag für GD mit fester Schrittweite: die halbe Stabilitätsgrenze 2/λmax = {l} (glatte Konvergenz, kein Überschießen).',
    'Proposed for fixed-step GD: half the stability limit 2/λmax = {l} (smooth convergence, no overshoot).':
      'Vorschlag für GD mit fester Schrittweite: die halbe Stabilitätsgrenze 2/λmax = {l} (glatte Konvergenz, kein Überschießen).',
    'The solver is slow on this problem, not stuck: working for {t} s without a new iterate (one evaluation takes about {e} s). It keeps going; fewer steps or bodies run faster.':
      'Der Löser ist bei diesem Problem langsam, nicht festgefahren: seit {t} s ohne neue Iterierte am Rechnen (eine Auswertung dauert etwa {e} s). Er rechnet weiter; weniger Schritte oder Körper laufen schneller.',
    'iterations {a}–{b}: dφ/du₁ {s} · dφ/du₂ {t} (the first two components)':
      'Iterationen {a}–{b}: dφ/du₁ {s} · dφ/du₂ {t} (die ersten beiden Komponenten)',
    'iterations {a}–{b}: dφ/du₁ {s} · dφ/du₂ {t}': 'Iterationen {a}–{b}: dφ/du₁ {s} · dφ/du₂ {t}',
    'step {k}: {d} m (Δx {x}, Δy {y})': 'Schritt {k}: {d} m (Δx {x}, Δy {y})',
    'keyframe {i} (step {k})': 'Keyframe {i} (Schritt {k})',
    'In the slice (d1, d2): 1 − αλ₁ = {f1} (λ₁ = {l1}: {w1}) · 1 − αλ₂ = {f2} (λ₂ = {l2}: {w2})':
      'Im Schnitt (d1, d2): 1 − αλ₁ = {f1} (λ₁ = {l1}: {w1}) · 1 − αλ₂ = {f2} (λ₂ = {l2}: {w2})',
    '1 − αλ₁ = {f1} (λ₁ = {l1}: {w1}) · 1 − αλ₂ = {f2} (λ₂ = {l2}: {w2})':
      '1 − αλ₁ = {f1} (λ₁ = {l1}: {w1}) · 1 − αλ₂ = {f2} (λ₂ = {l2}: {w2})',
    '(d1, d2) = ({a}, {b}) in the slice: u = {u} · φ = {phi}':
      '(d1, d2) = ({a}, {b}) im Schnitt: u = {u} · φ = {phi}',
    'The probe needs {n} controls; this point has {m}.':
      'Die Sonde braucht {n} Steuergrößen; dieser Punkt hat {m}.',
    'Contours of log₁₀ φ over ({a}, {b}), one every {d} decade; the path is iterations {i}–{j} of this run.':
      'Höhenlinien von log₁₀ φ über ({a}, {b}), eine je {d} Dekade; der Pfad sind die Iterationen {i}–{j} dieses Laufs.',
    'A slice, not the whole landscape: φ on the plane through iteration {i} spanned by d1, d2 (orthonormal, {from}); the path is the iterates {a}–{b} projected onto it.':
      'Ein Schnitt, nicht die ganze Landschaft: φ auf der Ebene durch Iteration {i}, aufgespannt von d1, d2 (orthonormal, {from}); der Pfad sind die Iterierten {a}–{b}, auf sie projiziert.',
    'from the last two steps': 'aus den letzten beiden Schritten',
    'from the last step and gradient': 'aus dem letzten Schritt und dem Gradienten',
    'from the gradient and a control axis': 'aus dem Gradienten und einer Steuergrößenachse',
    'Hessian 2JᵀJ in the slice at iteration {i}: λ₁ = {a}, λ₂ = {b} (green: its eigen-directions).':
      'Hesse-Matrix 2JᵀJ im Schnitt bei Iteration {i}: λ₁ = {a}, λ₂ = {b} (grün: ihre Eigenrichtungen).',
    'Hessian 2JᵀJ at iteration {i}: λ₁ = {a}, λ₂ = {b} (green: its eigen-directions).':
      'Hesse-Matrix 2JᵀJ bei Iteration {i}: λ₁ = {a}, λ₂ = {b} (grün: ihre Eigenrichtungen).',
    'The stability limit 2/λmax = {l} for fixed-step GD; step α = {a}, {verdict} (this run uses another method; the limit is for fixed-step GD).':
      'Die Stabilitätsgrenze 2/λmax = {l} für GD mit fester Schrittweite; Schrittweite α = {a}, {verdict} (dieser Lauf nimmt eine andere Methode; die Grenze gilt für GD mit fester Schrittweite).',
    'The stability limit 2/λmax = {l} for fixed-step GD; step α = {a}, {verdict}.':
      'Die Stabilitätsgrenze 2/λmax = {l} für GD mit fester Schrittweite; Schrittweite α = {a}, {verdict}.',
    "between 1/λmax and the limit: 1 − αλmax = {f} < 0, so each step overshoots the valley's bottom and the path zigzags":
      'zwischen 1/λmax und der Grenze: 1 − αλmax = {f} < 0, also schießt jeder Schritt über den Talboden hinaus, und der Pfad läuft im Zickzack',
    'below 1/λmax: 1 − αλmax = {f} ≥ 0, no overshoot along the steepest direction':
      'unter 1/λmax: 1 − αλmax = {f} ≥ 0, kein Überschießen in der steilsten Richtung',
    'above the limit: 1 − αλmax = {f}, the iterates swing ever wider':
      'über der Grenze: 1 − αλmax = {f}, die Iterierten schwingen immer weiter aus',
    'Grid {a} × {b}, {count} model steps.': 'Gitter {a} × {b}, {count} Modellschritte.',
    'Grid {a} × {b}, {count} model steps (coarser at N = {countN}: a grid may cost at most 2·10⁷ model steps).':
      'Gitter {a} × {b}, {count} Modellschritte (gröber bei N = {countN}: ein Gitter darf höchstens 2·10⁷ Modellschritte kosten).',
    'L-BFGS learns the curvature from its last {m} steps and line-searches each step (strong Wolfe), so it cannot diverge: no limit to respect.':
      'L-BFGS lernt die Krümmung aus seinen letzten {m} Schritten und sucht jeden Schritt entlang einer Linie (starke Wolfe-Bedingungen), kann also nicht divergieren: keine Grenze zu beachten.',
    'Target of step {k} at x {x} m, y {y} m. Drag it, or use the arrow keys (Shift moves further); P pins it, Delete removes it.':
      'Ziel von Schritt {k} bei x {x} m, y {y} m. Ziehen oder die Pfeiltasten nehmen (mit Umschalt weiter); P steckt es fest, Entf entfernt es.',
    'Pin keyframe #{i}: hold this target': 'Keyframe #{i} feststecken: dieses Ziel halten',
    'Remove keyframe #{i}': 'Keyframe #{i} entfernen',
    'Pinned: keyframe #{i} holds while others are dragged. Press to unpin.':
      'Festgesteckt: Keyframe #{i} bleibt, während andere gezogen werden. Drücken zum Lösen.',

    // The presets' one-line stories (the subtitle)
    'Gradient descent chooses the throw so the ball gets as near as it can to the {n} targets at step {k}. Drag a target.':
      'Der Gradientenabstieg wählt den Wurf so, dass der Ball den {n} Zielen bei Schritt {k} so nahe wie möglich kommt. Ziehen Sie ein Ziel.',
    'Gauss–Newton chooses the throw and a push at every step so the ball passes through the {n} targets at steps {a}, {b} and {c}, keeping the pushes small. Drag a target.':
      'Gauß–Newton wählt den Wurf und bei jedem Schritt einen Stoß so, dass der Ball durch die {n} Ziele bei den Schritten {a}, {b} und {c} geht und die Stöße klein bleiben. Ziehen Sie ein Ziel.',
    'Gauss–Newton chooses the throw so the ball, with the floor to bounce off and the ledge in its way, is at the target at step {k}. Drag the target.':
      'Gauß–Newton wählt den Wurf so, dass der Ball, mit dem Boden zum Abprallen und dem Sims im Weg, bei Schritt {k} am Ziel ist. Ziehen Sie das Ziel.',
    'Gauss–Newton chooses the throw so the ball, with the floor to bounce off, is at the target at step {k}. Drag the target.':
      'Gauß–Newton wählt den Wurf so, dass der Ball, mit dem Boden zum Abprallen, bei Schritt {k} am Ziel ist. Ziehen Sie das Ziel.',
    'Gauss–Newton chooses the throw and a push at every step so the ball, with the floor and the right wall to bounce off and a cup between the ledge and the right wall, is at the target at step {k} with the velocity it asks for, keeping the pushes small. Drag the target.':
      'Gauß–Newton wählt den Wurf und bei jedem Schritt einen Stoß so, dass der Ball, mit Boden und rechter Wand zum Abprallen und einem Becher zwischen Sims und rechter Wand, bei Schritt {k} mit der verlangten Geschwindigkeit am Ziel ist und die Stöße klein bleiben. Ziehen Sie das Ziel.',
    'Gauss–Newton moves the held end of the rope so its tip comes to rest on the target at step {k}. Nothing limits the hand’s speed (effort weight {w}), so it may move faster than a real hand could. Drag the target.':
      'Gauß–Newton bewegt das gehaltene Ende des Seils so, dass seine Spitze bei Schritt {k} auf dem Ziel zur Ruhe kommt. Nichts begrenzt das Tempo der Hand (Aufwandsgewicht {w}), sie kann sich also schneller bewegen als eine echte Hand. Ziehen Sie das Ziel.',
    'L-BFGS moves the held end of the rope so its tip is at the target at step {k}. Nothing limits the hand’s speed (effort weight {w}), so it may move faster than a real hand could. Drag the target.':
      'L-BFGS bewegt das gehaltene Ende des Seils so, dass seine Spitze bei Schritt {k} am Ziel ist. Nichts begrenzt das Tempo der Hand (Aufwandsgewicht {w}), sie kann sich also schneller bewegen als eine echte Hand. Ziehen Sie das Ziel.',
    'L-BFGS pushes every particle of the rope at every step so particle {p} is at the target at steps {a}, {b}, {c} and {d}, keeping the pushes small. Drag a target.':
      'L-BFGS stößt jedes Teilchen des Seils bei jedem Schritt so, dass Teilchen {p} bei den Schritten {a}, {b}, {c} und {d} am Ziel ist und die Stöße klein bleiben. Ziehen Sie ein Ziel.',
    'L-BFGS chooses a push at every step so the smoke is at the target at step {k}, keeping the pushes small. Drag the target.':
      'L-BFGS wählt bei jedem Schritt einen Stoß so, dass der Rauch bei Schritt {k} am Ziel ist und die Stöße klein bleiben. Ziehen Sie das Ziel.',

    // The lesson's frame
    '{n}. Discretize: the simulation is a function applied step by step':
      '{n}. Diskretisieren: die Simulation ist eine Funktion, Schritt für Schritt angewandt',
    '{n}. Controls (“god forces”)': '{n}. Steuergrößen („Gotteskräfte“)',
    '{n}. Objective': '{n}. Zielfunktion',
    '{n}. Sensitivities': '{n}. Sensitivitäten',
    '{n}. Update': '{n}. Aktualisierung',
    '{step}: show this step of the lesson': '{step}: diesen Schritt der Lektion zeigen',
    'Step {n}: {name}': 'Schritt {n}: {name}',
    Discretize: 'Diskretisieren',
    'predicted step {k}': 'vorhergesagter Schritt {k}',
    '{count} values': '{count} Werte',
    'Gradient descent chooses the throw so the ball is at the target at step {k}. Drag the target.':
      'Der Gradientenabstieg wählt den Wurf so, dass der Ball bei Schritt {k} am Ziel ist. Ziehen Sie das Ziel.',
    'fixed-step GD · step {a} ≤ stability limit {b}':
      'GD mit fester Schrittweite · Schrittweite {a} ≤ Stabilitätsgrenze {b}',
    'fixed-step GD · step {a} > stability limit {b}':
      'GD mit fester Schrittweite · Schrittweite {a} > Stabilitätsgrenze {b}',
    '{n} it/s': '{n} It./s',
    'iteration {i}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>':
      'Iteration {i}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
    'initial velocity v₀ = ({v}) m/s<extra></extra>': 'Anfangsgeschwindigkeit v₀ = ({v}) m/s<extra></extra>',
    'Live · iteration {n}': 'Live · Iteration {n}',
    'Iterations {a}–{b} of this run can be shown':
      'Die Iterationen {a}–{b} dieses Laufs können gezeigt werden',
    'Target of step {k}: drag it, or arrow keys': 'Ziel von Schritt {k}: ziehen oder Pfeiltasten',
    'Gradient by {how} · {t} per value + gradient': 'Gradient durch {how} · {t} je Wert + Gradient',
    'Target (keyframe {i} of {n})': 'Ziel (Keyframe {i} von {n})',
    'Iteration {i} of this run · timestep i = {k} (point at the arc or a column of the sensitivity table to choose i)':
      'Iteration {i} dieses Laufs · Zeitschritt i = {k} (auf die Bahn oder eine Spalte der Sensitivitätstabelle zeigen, um i zu wählen)',

    // The sensitivity table (sensitivityTable.ts)
    'Iteration {i}: states and their sensitivities to the controls at each timestep':
      'Iteration {i}: die Zustände und ihre Sensitivitäten zu den Steuergrößen bei jedem Zeitschritt',
    'Timestep {i}: hover to highlight it on the arc':
      'Zeitschritt {i}: darauf zeigen, um ihn auf der Bahn hervorzuheben',
    '{x} at each timestep': '{x} bei jedem Zeitschritt',
    'How {x} changes with control c{j} = {name}': 'Wie sich {x} mit der Steuergröße c{j} = {name} ändert',
    'steps {a}–{b} of 0–{n}': 'Schritte {a}–{b} von 0–{n}',
    'controls c{a}–c{b} ({names}) of {n}': 'Steuergrößen c{a}–c{b} ({names}) von {n}',
    'force at step {k}': 'Kraft bei Schritt {k}',
    'force at step {k}: show the sensitivities to the force acting from the first shown step':
      'Kraft bei Schritt {k}: die Sensitivitäten zur Kraft zeigen, die ab dem ersten gezeigten Schritt wirkt',
    // The solver's health (runController.ts): what it did, and what the page did then
    'stopped answering for {t} s': 'antwortete {t} s lang nicht',
    'crashed ({m})': 'stürzte ab ({m})',
    'sent a malformed message ({m})': 'schickte eine fehlerhafte Nachricht ({m})',
    'reported an error ({m})': 'meldete einen Fehler ({m})',
    'sent an unknown message ({m})': 'schickte eine unbekannte Nachricht ({m})',
    'resumes from its last checkpoint (iteration {i})':
      'macht bei seinem letzten Sicherungspunkt weiter (Iteration {i})',
    'The solver {what}; a fresh one was started and {from}.':
      'Der Löser {what}; ein neuer wurde gestartet und {from}.',
    'The solver {what} again within {t} s on this scenario, so it was not restarted. Change a setting or press Reset to try again.':
      'Der Löser {what}, bei diesem Szenario erneut innerhalb von {t} s; daher wurde er nicht neu gestartet. Eine Einstellung ändern oder Zurücksetzen drücken, um es noch einmal zu versuchen.',
    'Open the last good scenario ({name})': 'Das letzte gültige Szenario öffnen ({name})',
    'The solver rejected these settings: {m}': 'Der Löser hat diese Einstellungen abgelehnt: {m}',
    'Solver error: {m}': 'Fehler des Lösers: {m}',
    // A link's values the page does not have (pageParts.ts, palette.ts)
    "The link's {key}= names {values}, which the page does not have (ignored; allowed: {allowed}).":
      'Der Link nennt bei {key}= {values}, was die Seite nicht hat (ignoriert; erlaubt: {allowed}).',
    "The link's {key}= names {values} and {n} more, which the page does not have (ignored; allowed: {allowed}).":
      'Der Link nennt bei {key}= {values} und {n} weitere, was die Seite nicht hat (ignoriert; erlaubt: {allowed}).',
    "The link's palette={v} is not a palette: the standard colours are shown (palette={a} or palette={b}).":
      'Der Link nennt palette={v}, keine Palette: die Standardfarben werden gezeigt (palette={a} oder palette={b}).',
    // A keyframe's particle (keyframeBodies.ts particleLabel) and the targets' names (targetHandles.ts)
    'particle {j}': 'Teilchen {j}',
    'particle {p} of {n}': 'Teilchen {p} von {n}',
    'particle {p} of {n} ({name})': 'Teilchen {p} von {n} ({name})',
    'Target of {what} at step {k}: drag it, or arrow keys':
      'Ziel von {what} bei Schritt {k}: ziehen oder Pfeiltasten',
    'Pinned target of step {k}: P unpins it': 'Festgestecktes Ziel von Schritt {k}: P löst es',
    'Pinned target of {what} at step {k}: P unpins it':
      'Festgestecktes Ziel von {what} bei Schritt {k}: P löst es',
    'Target of {what} at step {k} at x {x} m, y {y} m. Drag it, or use the arrow keys (Shift moves further); P pins it, Delete removes it.':
      'Ziel von {what} bei Schritt {k} bei x {x} m, y {y} m. Ziehen oder die Pfeiltasten nehmen (mit Umschalt weiter); P steckt es fest, Entf entfernt es.',
    'Pinned target of step {k} at x {x} m, y {y} m. It holds; P unpins it, Delete removes it.':
      'Festgestecktes Ziel von Schritt {k} bei x {x} m, y {y} m. Es bleibt; P löst es, Entf entfernt es.',
    'Pinned target of {what} at step {k} at x {x} m, y {y} m. It holds; P unpins it, Delete removes it.':
      'Festgestecktes Ziel von {what} bei Schritt {k} bei x {x} m, y {y} m. Es bleibt; P löst es, Entf entfernt es.',
    // The readout's bounces (surfaces.ts bounceSummary): a count, then the first contacts as a list
    'floor at step {k}': 'Boden bei Schritt {k}',
    'ledge at step {k}': 'Sims bei Schritt {k}',
    'left wall at step {k}': 'linke Wand bei Schritt {k}',
    'right wall at step {k}': 'rechte Wand bei Schritt {k}',
    'ledge side at step {k}': 'Simsseite bei Schritt {k}',
    '{count} ({list})': '{count} ({list})',
    '{count} ({list}, … {countMore} more)': '{count} ({list}, … {countMore} weitere)',
    '{count} ({list}); {m} of them marked': '{count} ({list}); {m} davon markiert',
    '{count} ({list}, … {countMore} more); {m} of them marked':
      '{count} ({list}, … {countMore} weitere); {m} davon markiert',
    '{summary}; the cap of contacts per step was reached in {where}: the ball was stopped at its last contact ({contact}) for the rest of the step instead of passing through a surface':
      '{summary}; die Grenze der Kontakte je Schritt wurde in {where} erreicht: der Ball wurde bei seinem letzten Kontakt ({contact}) für den Rest des Schritts angehalten, statt durch eine Fläche zu gehen',
    '{n} steps ({list})': '{n} Schritten ({list})',
    '{n} steps ({list}, … {more} more)': '{n} Schritten ({list}, … {more} weiteren)',

    // The transport, the time slider and the history (transport.ts, timeSlider.ts, store.ts)
    'Step: back to the live run (iteration {i}), then one iteration from there (S or →)':
      'Schritt: zurück zum laufenden Lauf (Iteration {i}), dann eine Iteration von dort (S oder →)',
    'Step: back to the live run, then one iteration from there (S or →)':
      'Schritt: zurück zum laufenden Lauf, dann eine Iteration von dort (S oder →)',
    'iteration {i}': 'Iteration {i}',
    'iteration {i} (live)': 'Iteration {i} (live)',
    'History: iteration {i}, not the live run': 'Verlauf: Iteration {i}, nicht der laufende Lauf',
    'History: iteration {i}, not the live run (live: {j})':
      'Verlauf: Iteration {i}, nicht der laufende Lauf (live: {j})',
    'Showing iteration {i}, not the live run (live: iteration {j}; Step goes on from there)':
      'Gezeigt: Iteration {i}, nicht der laufende Lauf (live: Iteration {j}; Schritt macht von dort weiter)',
    'Iterations {a}–{b} of this run can be shown (older ones are not kept)':
      'Die Iterationen {a}–{b} dieses Laufs können gezeigt werden (ältere werden nicht behalten)',
    // Saving a figure, the table's exports, the charts' and views' loading (figureButtons.ts, …)
    'The figure could not be saved: {m}': 'Die Abbildung konnte nicht gespeichert werden: {m}',
    'Copied the table (iteration {i}) as {kind}.': 'Die Tabelle (Iteration {i}) wurde als {kind} kopiert.',
    'the table (iteration {i}) as {kind}': 'die Tabelle (Iteration {i}) als {kind}',
    'The charts could not be loaded ({m}). The solver, fields and table still work.':
      'Die Diagramme konnten nicht geladen werden ({m}). Löser, Felder und Tabelle funktionieren weiter.',
    '{what} could not be loaded ({m}). The rest of the page still works.':
      '{what} konnte nicht geladen werden ({m}). Der Rest der Seite funktioniert weiter.',
    '{what} could not be loaded ({m}).': '{what} konnte nicht geladen werden ({m}).',
    // The stalled run (readout.ts stallText) and its remedy
    'Stalled, not converged: {m} found no step that lowers φ = {v}. The objective has a kink here (a contact moving from one step to the next, say): this shows no compromise, and the keyframes may still be met from elsewhere.':
      'Festgefahren, nicht konvergiert: {m} fand keinen Schritt, der φ = {v} senkt. Die Zielfunktion hat hier einen Knick (etwa ein Kontakt, der von einem Schritt in den nächsten wandert): das zeigt keinen Kompromiss, und die Keyframes sind von anderswo vielleicht noch erreichbar.',
    'Stalled, not converged: {m} found no step that lowers φ = {v}, yet the linearized model reaches φ = {l} from here. The objective has a kink here (a contact moving from one step to the next, say): this shows no compromise, and the keyframes may still be met from elsewhere.':
      'Festgefahren, nicht konvergiert: {m} fand keinen Schritt, der φ = {v} senkt, doch das linearisierte Modell erreicht von hier φ = {l}. Die Zielfunktion hat hier einen Knick (etwa ein Kontakt, der von einem Schritt in den nächsten wandert): das zeigt keinen Kompromiss, und die Keyframes sind von anderswo vielleicht noch erreichbar.',
    'Switch to {m} and go on': 'Zu {m} wechseln und weitermachen',
    'Runs {m} from this iterate': 'Rechnet mit {m} von dieser Iterierten weiter',
    'Runs {m} from this iterate: {note}': 'Rechnet mit {m} von dieser Iterierten weiter: {note}',
    'Switch to {m} and go on. Runs {n} from this iterate':
      'Zu {m} wechseln und weitermachen. Rechnet mit {n} von dieser Iterierten weiter',
    'Switch to {m} and go on. Runs {n} from this iterate: {note}':
      'Zu {m} wechseln und weitermachen. Rechnet mit {n} von dieser Iterierten weiter: {note}',
    // Links and files (fileActions.ts): the core's own message stays as the CLI writes it
    'The link’s scenario could not be used: {m}. Showing the lecture example.':
      'Das Szenario des Links war nicht verwendbar: {m}. Gezeigt wird das Beispiel der Vorlesung.',
    'The link’s scenario could not be used: {m}. Showing the lecture example (Undo returns to your scenario).':
      'Das Szenario des Links war nicht verwendbar: {m}. Gezeigt wird das Beispiel der Vorlesung (Rückgängig führt zu Ihrem Szenario zurück).',
    'The link\'s preset= names "{id}", which is not a preset (showing the lecture example; presets: {list}).':
      'Der Link nennt bei preset= „{id}“, das keine Voreinstellung ist (gezeigt wird das Beispiel der Vorlesung; Voreinstellungen: {list}).',
    'Copy this link: {url}': 'Diesen Link kopieren: {url}',
    '{file} could not be used: {m}': '{file} war nicht verwendbar: {m}',
    'Loaded {file}.': '{file} geladen.',
    'At most {n} keyframes: remove one to add another.':
      'Höchstens {n} Keyframes: einen entfernen, um einen weiteren hinzuzufügen.',
    // The lecture tour's bar and facts (tour.ts)
    'Lecture tour: {title}': 'Vorlesungstour: {title}',
    '{k}/{n} · {title}:': '{k}/{n} · {title}:',
    '{k}/{n} · {title} · iteration {i}:': '{k}/{n} · {title} · Iteration {i}:',
    'u has {n} numbers: waiting for the first iterate…': 'u hat {n} Zahlen: warte auf die erste Iterierte…',
    'u has {n} numbers. φ and all of dφ/du by the adjoint: {t} per iterate, one sweep forward and one back. Forward sensitivities would carry {m} columns through every step, about {k} times the work.':
      'u hat {n} Zahlen. φ und ganz dφ/du durch die adjungierte Methode: {t} je Iterierte, ein Durchlauf vorwärts und einer zurück. Vorwärtssensitivitäten trügen {m} Spalten durch jeden Schritt, etwa {k}-mal so viel Arbeit.',
    'u has {n} numbers. φ and dφ/du by forward sensitivities, {m} columns through every step: {t} per iterate. The adjoint would take one sweep back.':
      'u hat {n} Zahlen. φ und dφ/du durch Vorwärtssensitivitäten, {m} Spalten durch jeden Schritt: {t} je Iterierte. Die adjungierte Methode bräuchte einen Durchlauf zurück.',
    'u has {n} numbers. dφ/du by finite differences: {t} per iterate.':
      'u hat {n} Zahlen. dφ/du durch finite Differenzen: {t} je Iterierte.',

    // A field's message for bad text (form.ts notANumber, rangeWords; the core's range sentences)
    'Enter a value: {allowed}.': 'Einen Wert eingeben: {allowed}.',
    '“{t}” is not a number; enter {allowed}.': '„{t}“ ist keine Zahl; {allowed} eingeben.',
    'a number from {a} to {b}': 'eine Zahl von {a} bis {b}',
    'a whole number from {a} to {b}': 'eine ganze Zahl von {a} bis {b}',
    'a number greater than {a} and at most {b}': 'eine Zahl größer als {a} und höchstens {b}',
    'a whole number greater than {a} and at most {b}': 'eine ganze Zahl größer als {a} und höchstens {b}',
    'a number at least {a} and below {b}': 'eine Zahl von mindestens {a} und unter {b}',
    'a whole timestep from 0 to N = {n}': 'ein ganzzahliger Zeitschritt von 0 bis N = {n}',
    'one of {list}': 'eine von {list}',
    'Choose one of {list}.': 'Eine von {list} wählen.',
    // A keyframe's particle field (keyframeBodies.ts parseParticle)
    'a whole particle number from 1 to {n} (1 is the {a}, {m} the {b})':
      'eine ganze Teilchennummer von 1 bis {n} (1: {a}, {m}: {b})',
    'Enter {allowed}.': '{allowed} eingeben.',
    'Must be {allowed}, got “{t}”.': 'Muss {allowed} sein, war „{t}“.',

    // A worksheet's locks (locks.ts): what the lock kept, one part or a list of them
    'Locked by this worksheet’s link: {list} cannot change, so that scenario was not opened (the last one keeps running).':
      'Durch den Link dieses Arbeitsblatts gesperrt ({list}): dieses Szenario wurde nicht geöffnet (das letzte läuft weiter).',
    'Locked by this worksheet’s link: {list} and {last} cannot change, so that scenario was not opened (the last one keeps running).':
      'Durch den Link dieses Arbeitsblatts gesperrt ({list} und {last}): dieses Szenario wurde nicht geöffnet (das letzte läuft weiter).',
    'Locked by this worksheet’s link: {list} kept the link’s value.':
      'Durch den Link dieses Arbeitsblatts gesperrt ({list}): der Wert des Links bleibt.',
    'Locked by this worksheet’s link: {list} and {last} kept the link’s values.':
      'Durch den Link dieses Arbeitsblatts gesperrt ({list} und {last}): die Werte des Links bleiben.',
  },
  // Plotly's words on the mode bar and in its notices (the buttons the charts keep; see translate.ts)
  plotly: {
    'Download plot as a PNG': 'Diagramm als PNG herunterladen',
    'Download plot': 'Diagramm herunterladen',
    'Preparing image - this may take a few seconds':
      'Das Bild wird vorbereitet – das kann einige Sekunden dauern',
    'Image download succeeded': 'Bild heruntergeladen',
    'Sorry, there was a problem downloading your image!':
      'Das Bild konnte leider nicht heruntergeladen werden.',
    Zoom: 'Zoom',
    Pan: 'Verschieben',
    'Zoom in': 'Hineinzoomen',
    'Zoom out': 'Herauszoomen',
    Autoscale: 'Automatische Skalierung',
    'Reset axes': 'Achsen zurücksetzen',
    'Toggle Spike Lines': 'Hilfslinien an/aus',
    'Show closest data on hover': 'Nächste Daten beim Überfahren zeigen',
    'Compare data on hover': 'Daten beim Überfahren vergleichen',
    'Double-click to zoom back out': 'Doppelklick zum Herauszoomen',
  },
};

export default de;
