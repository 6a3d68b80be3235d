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
    'True proportions': 'Echte Proportionen',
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
    'Reset to the initial guess, iteration 0 (R)': 'Zurück zur Anfangsschätzung, Iteration 0 (R)',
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
      'Echte Proportionen: derselbe Maßstab auf beiden Achsen (aus: jede Achse passt sich der Bahn an)',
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
    'Reset all settings to the current preset': 'Alle Einstellungen auf die aktuelle Vorlage zurücksetzen',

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
    'Download plot as a png': 'Diagramm als PNG herunterladen',
    'Download plot': 'Diagramm herunterladen',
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

    // Worksheet locks (locks.ts)
    'Locked by this worksheet’s link': 'Durch den Link dieses Arbeitsblatts gesperrt',
  },
  patterns: {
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
  },
};

export default de;
