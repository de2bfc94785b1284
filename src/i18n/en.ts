/**
 * English texts. Every string a person reads lives here and in ru.ts; keys are shared and
 * the Russian dictionary is typed against this one, so a missing key fails to compile.
 * `{name}` marks a value filled in by `t()`.
 */
export const commonEn = {
  'app.title': 'Quaternion Geometry',
  'app.tagline': 'See why quaternion multiplication turns space: cylinders, planes and arcs.',
  'app.language': 'Language',
  'app.chapters': 'Chapters',
  'app.controls': 'Controls',
  'app.readouts': 'Numbers',
  'app.figureSlot': 'The chapter’s drawing',
  'app.explanation': 'What to look at',
  'app.sceneAlt':
    'Three arrows from the origin: q (green), p (blue) and their product qp (red), with a translucent cylinder about the axis of q and the path of the tip of qp.',
  'app.noWebgl':
    'This browser could not start WebGL, so the 3D picture is not shown. The numbers and explanations below still follow every control.',
  'app.flatCaption':
    'The same picture drawn flat, as seen from the starting view: the vector parts as arrows and, dashed, the whole path of the product’s tip.',
  'app.flatMissing': 'Not drawn, because its vector part is zero: {list}.',
  'app.chapterError': 'This chapter failed to draw: {message}. The other chapters still work.',
  'app.retry': 'Try again',
  'app.urlNotice': 'Ignored from the link: {list}. The rest of the link was applied.',
  'app.pager': 'Chapters in order',
  'app.previousChapter': 'Previous chapter',
  'app.nextChapter': 'Next chapter',
  'recap.title': 'What to take away',
  'recap.intro':
    'The whole explorer rests on four ideas from the article. Each has a chapter where you can see it again:',
  'recap.frames':
    'Pick the frame that suits the pair: with q along z and p in the yz-plane, left-multiplying p by q (qp) turns two planes, (w, z) and (x, y), each by φ.',
  'recap.unit':
    'Think of unit quaternions, cos φ + n sin φ: a length is just a factor, and q and −q make the same rotation but different products.',
  'recap.planes':
    'Look at two planes, or at 3 + 1 dimensions, rather than all four at once: the (w, z) and (x, y) planes, and the unit ball with its scalar part.',
  'recap.reciprocity':
    'Read a product both ways: qp is q acting on p from the left and p acting on q from the right, one point on two cylinders.',
  'app.panel': 'Chapter panel',
  'app.showControls': 'Show controls',
  'app.hideControls': 'Hide controls',
  'app.locked': 'The parameters of this figure are fixed.',
  'share.menu': 'Share',
  'share.copyLink': 'Copy link',
  'share.linkCopied': 'Link copied.',
  'share.copyFailed': 'Could not copy: the browser refused.',
  'share.embed': 'Embed…',
  'share.embedTitle': 'Embed this figure',
  'share.embedControls': 'Show the controls',
  'share.embedLock': 'Lock the parameters',
  'share.embedAutoplay': 'Play φ on load',
  'share.embedSnippet': 'HTML to paste into a slide or a page',
  // embed dialog: size and preview
  'share.embedSize': 'Size',
  'share.embedResponsive': 'The slide’s width, {ratio}',
  'share.embedPreview': 'Preview',
  'share.copySnippet': 'Copy HTML',
  'share.copied': 'Copied',
  'share.close': 'Close',
  'share.noFigure':
    'This chapter’s figure is text and formulas, not a picture: copy them with “Copy LaTeX” or download them as .tex.',
  'share.latex': 'Copy LaTeX',
  'share.latexCopied':
    'LaTeX copied: the formulas and their sentences, for a document with amsmath, amssymb and xcolor.',
  'share.addStep': 'Add this state to the lecture ({count} so far)',
  'share.clearSteps': 'Clear the lecture',
  'share.present': 'Presenter mode',
  // A lecture's limit (seq=).
  'share.lectureFull': 'The lecture is full: it holds at most {max} states',
  // LaTeX export: the .tex downloads and the sentence on the frame of the numbers
  'share.latexArticle': 'Download .tex (article)',
  'share.latexBeamer': 'Download .tex (beamer)',
  'share.latexNone': 'This view has no formulas to export.',
  'latex.frameNote':
    'The numbers are those of the view at the link in this file’s header, with the figure in the {frame}.',
  'latex.noFrameNote': 'The numbers are those of the view at the link in this file’s header.',
  'latex.frame.world': 'world frame',
  'latex.frame.q': 'q-frame',
  'latex.frame.p': 'p-frame',
  // the lecture builder
  'share.editLecture': 'Edit the lecture…',
  // exports: the export dialog and the single-file download
  'export.open': 'Export picture…',
  'export.title': 'Export the figure',
  'export.size': 'Size',
  'export.sizeSlide': 'Slide, {size}',
  'export.sizeCurrent': 'As shown, {size}',
  'export.sizeDouble': 'Twice as shown, {size}',
  'export.transparent': 'Transparent background',
  'export.hint3d':
    'The view is drawn again at this size, labels included; the camera keeps its place, and a wider picture shows more at the sides.',
  'export.hint2d':
    'The drawing is scaled to fit the picture. The SVG file has its colours written in and opens on its own.',
  'export.hintSvg':
    'The SVG file holds the 2D drawings beside the view, with their colours written in.',
  'export.png': 'Download PNG',
  'export.svg': 'Download SVG',
  'export.failed': 'The picture could not be made in this browser.',
  'export.singleFile': 'Download as one file',
  'export.singleFileFailed':
    'The one-file copy is not part of this site’s build, so it cannot be downloaded here.',
  'lecture.title': 'The lecture',
  'lecture.intro':
    'Collect the views you want to show, in order. Each step can have a title and a note, which presenter mode and a lecture embed show with it. The lecture travels in the link, so nothing is stored anywhere else.',
  'lecture.empty': 'No steps yet. Set up a view, then add it here.',
  'lecture.add': 'Add this view',
  'lecture.copyLink': 'Copy the lecture’s link',
  'lecture.embed': 'Embed the lecture…',
  'lecture.present': 'Present it',
  'lecture.clearConfirm': 'Click again to remove every step',
  'lecture.show': 'Show',
  'lecture.showStep': 'Show step {n}',
  'lecture.moveUp': 'Move step {n} up',
  'lecture.moveDown': 'Move step {n} down',
  'lecture.remove': 'Remove step {n}',
  'lecture.stepTitle': 'Title of step {n}',
  'lecture.stepNote': 'Note for step {n}',
  'lecture.budget': '{steps} of {maxSteps} steps; {used} of {max} characters of the link',
  'lecture.tooLong':
    'The link cannot hold more: a lecture takes at most {max} characters. Shorten a note or remove a step.',
  'present.toolbar': 'Lecture',
  'embed.toolbar': 'Play and lecture steps',
  'present.previous': 'Previous',
  'present.next': 'Next',
  'present.position': 'Step {step} of {count}',
  'present.exit': 'Leave presenter mode',
  'keys.title': 'Keyboard shortcuts',
  'keys.play': 'Play or pause the chapter’s angle',
  'keys.step': 'Step the angle by 1° (in presenter mode: the lecture)',
  'keys.sequence': 'Next or previous step of the lecture (a clicker sends these)',
  'keys.chapter': 'Next or previous chapter',
  'keys.reset': 'Reset the parameters',
  'keys.view': 'Reset the view',
  'keys.clear': 'Clear the traces',
  'keys.language': 'Switch between English and Russian',
  'keys.present': 'Presenter mode on or off',
  'keys.help': 'This list',
  'keys.escape': 'Close a dialog, or leave presenter mode',
  'app.updateReady': 'A new version of the explorer is ready.',
  'app.reload': 'Reload',
  'app.contextLost': 'The 3D picture was interrupted by the graphics driver; it is being restored.',
  // Storage that the browser blocks (sandboxed or third-party frames, private mode, a full disk)
  'app.storageBlocked':
    'Your language and theme will not be remembered here: this browser does not let the page store anything.',
  'app.loading': 'Loading the chapter…',
  'app.loadError':
    'This chapter could not be loaded ({message}). It is tried again by itself as soon as the connection allows.',
  'app.dismiss': 'Dismiss',
  // Parts of the page loaded later (KaTeX, the 3D scene, a chapter) that failed and are retried
  'app.retrying': 'Part of the page could not be loaded; retrying.',
  'app.retryingStuck':
    'Part of the page still could not be loaded. Reloading may help: the link keeps this view.',
  // The welcome page, which a link without ch= opens before the first chapter.
  'welcome.name': 'Welcome page',
  'welcome.title': 'Quaternion multiplication, made visible',
  'welcome.source':
    'This explorer follows the article {article} (“A geometric understanding of quaternions”, in Russian) by vivkvv, who also wrote its companion program {program}. Change the angles and the axes and watch the product move along cylinders, planes and arcs on a sphere.',
  'welcome.articleTitle': '“Геометрическое понимание кватернионов”',
  'welcome.start': 'Start with {chapter}',
  'welcome.whatTitle': 'What a quaternion is',
  'welcome.what': 'Four numbers, written with the scalar part first:',
  'welcome.whatParts':
    'where $i^2 = j^2 = k^2 = ijk = -1$. The number $q_0$ is the scalar part, and $(q_1, q_2, q_3)$ is the vector part, drawn as an arrow from the origin.',
  'welcome.unit': 'A unit quaternion ($|q| = 1$) is an angle φ and an axis n, a unit vector:',
  'welcome.unitAngle':
    'φ is the quaternion’s own angle. The rotation $p \\mapsto q\\,p\\,q^{-1}$ turns a vector $p$ about $n$ by twice that angle, 2φ.',
  'welcome.seeTitle': 'What you see',
  'welcome.seeQ':
    'Green arrow: q, the quaternion that acts. Its axis n is the thin line of the same colour.',
  'welcome.seeP': 'Blue arrow: p, the quaternion it acts on, with its axis m.',
  'welcome.seeProduct': 'Red arrow: the product, such as qp or q p q⁻¹.',
  'welcome.seeTrace':
    'Light grey line: the trace, the path the product’s tip has drawn so far. Translucent cylinders and circles are the surfaces that path stays on.',
  'welcome.seeHandle':
    'Knob at the tip of an axis: drag it to turn that axis. In a 3D view, drag anywhere else to turn the view.',
  'welcome.seeLabels':
    'Every object is also labelled, so colour is never the only cue. The scalar part of each quaternion is in the numbers beside the figure.',
  'welcome.chapters': 'The chapters, in the article’s order',
  'welcome.chaptersNote': 'Each chapter ends with “Next chapter”, so you can read them in turn.',
  // The welcome: the chapters after the article's own.
  'welcome.beyond': 'Beyond the article',
  'welcome.help': 'The ? button at the top, or the ? key, shows how to use the page and its keys.',
  'welcome.backDirection': 'Before the chapters',
  // The ? overlay: how to use the page, beside its keys.
  'help.title': 'How to use the page',
  'help.orbit':
    'Drag the figure to turn the view; the wheel or a pinch zooms. “Reset view” (V) brings the first view back.',
  'help.handle': 'Drag the knob at the tip of an axis to turn that axis.',
  'help.controls':
    'Sliders set the angles and the axes. The box beside each takes a typed value: degrees, or an axis as x y z. Enter applies it.',
  'help.play': '“Play φ” turns the angle by itself, at the speed set in the controls.',
  'help.share':
    '“Share” copies a link to exactly this view, or the HTML that embeds the figure in a slide or a page.',
  'help.language': 'English and Russian: the switch in the header, or L.',

  'url.unknownVersion': 'unknown version of the link format',
  'url.unknownChapter': 'no such chapter',
  'url.unknownLanguage': 'no such language',
  'url.notDegrees': 'not a number of degrees',
  'url.zeroAxis': 'the zero axis has no direction',
  'url.notAxis': 'not three finite numbers',
  'url.notNumber': 'not a number',
  'url.outOfRange': 'outside {min}–{max}',
  'url.notBoolean': 'must be 0 or 1',
  'url.unknownObject': 'names an object that does not exist',
  'url.unreadable': 'the link could not be read',
  'url.tooMany': 'more than {max} parameters',
  'url.unknownParam': 'unknown parameter',
  'url.duplicate': 'given more than once; the first was used',
  'url.notComplex': 'not a modulus and an angle, such as 1.2,30',
  'url.unknownAngle': 'names an angle other than phi and theta',
  'url.unknownFrame': 'no such frame',
  'url.unknownKeys': 'the only value is keys=host (every clicker key goes to the slides)',
  'url.badSequence': 'one of its states is not a valid link',
  'url.tooLong': 'value too long',
  'url.notRotation': 'not a rotation this page can read',
  'url.notOneOf': 'must be one of: {list}',
  'url.notCell': 'not a row and a column of 1, i, j, k, such as ij',
  // A lecture's limits (seq=).
  'url.stepTooLong': 'a step’s title or note is too long (at most {title} and {note} characters)',
  'url.tooManyStates': 'a lecture holds at most {max} states, and this one has {count}',
  'url.lectureTooLong': 'a lecture’s states may take at most {max} characters together',

  'object.q': 'q',
  'object.p': 'p',
  'object.qp': 'qp',
  'object.pq': 'pq',
  'object.axisN': 'axis n of q',
  'object.axisM': 'axis m of p',
  'object.cylinder': 'cylinder about n',
  'object.trace': 'trace of qp',
  'object.path': 'whole ellipse',
  'object.axes': 'coordinate axes',
  'object.labels': 'labels',
  'object.scalar': 'scalar parts (bars beside the tips)',
  // What a knob in the 3D view does (hover and focus), and its name for the keyboard.
  'handle.hint.n': 'drag to turn the axis n of q',
  'handle.hint.m': 'drag to turn the axis m of p',
  'handle.keys.n': 'Axis n of q: drag the knob, or turn it with the arrow keys',
  'handle.keys.m': 'Axis m of p: drag the knob, or turn it with the arrow keys',

  'control.phi': 'Quaternion angle φ of q',
  'control.theta': 'Quaternion angle θ of p',
  'control.angleInput': '{name} in degrees',
  'control.rotationNote': 'rotation angle 2{name} = {value}',
  'control.axisOf': 'Axis of {name}',
  'control.azimuth': 'Azimuth of the axis of {name}',
  'control.elevation': 'Elevation of the axis of {name}',
  'control.azimuthShort': 'azimuth',
  'control.elevationShort': 'elevation',
  'control.axisTyped': 'Axis of {name} as x y z',
  'control.apply': 'Apply',
  'control.play': 'Play {name}',
  'control.pause': 'Pause {name}',
  'control.speed': 'Speed, degrees per second',
  'control.show': 'Show',
  'control.clearTrace': 'Clear trace',
  'control.presets': 'Presets',
  'control.presetChoose': 'Choose a preset…',
  'control.resetView': 'Reset view',
  'control.frame': 'Frame',
  'frame.world': 'World',
  'frame.q': 'q-frame',
  'frame.p': 'p-frame',
  'preset.example': 'The article’s example (§7)',
  'preset.ij': 'q along i, p along j',
  'preset.parallel': 'Parallel axes',
  'preset.antiparallel': 'Antiparallel axes',
  'preset.perpendicular': 'Perpendicular axes',
  'preset.qOne': 'q = 1',
  'preset.pMinusOne': 'p = −1',
  'control.reset': 'Reset',

  'error.notNumber': '“{value}” is not a number. Type a number of degrees, such as 45.',
  'error.notFinite': '“{value}” is too large to be an angle. Type a number of degrees, such as 45.',
  'error.axisFormat':
    'Type three numbers separated by spaces, such as 1 0.5 2 (a decimal point or a decimal comma, as you like).',
  'error.axisZero': 'The axis (0, 0, 0) has no direction. At least one component must be non-zero.',
  'error.axisNotFinite': 'Every component of the axis must be a finite number.',
  // Angles of any size (README, "Controls"), and a lecture's limit.
  'error.angleTooLong':
    '“{value}” is longer than {max} characters. An angle of any size is read: write a long one in exponent notation, such as 1e20.',

  'readout.q': 'q = cos φ + n sin φ',
  'readout.p': 'p = cos θ + m sin θ',
  'readout.qp': 'qp',
  'readout.angles': 'quaternion angle φ = {phi}; rotation angle 2φ = {twoPhi}',
  'object.cylinderM': 'cylinder about m',
  // A (w, z) part that counts as 0 (ZERO_PART) in a polar form.
  'readout.wzAngleUndefined':
    '{name}: angle undefined (the (w, z) part is 0), so its polar form is written 0.',
  // Left and right multiplication turn by the quaternion angle itself, not by twice it.
  'readout.turnLeft': 'quaternion angle φ = {phi}; qp turns the part of p across n by φ = {phi}',
  'readout.turnRight':
    'quaternion angle θ = {theta}; qp turns the part of q across m by −θ = {minusTheta}',

  // Glossary: the definitions that chapter texts show beside a term ([[id|label]], prose.ts).
  'glossary.vec':
    'The vector part of a quaternion: for q = q₀ + i q₁ + j q₂ + k q₃ it is $\\vec q$ = (q₁, q₂, q₃), the arrow that the scene draws for q. For a unit quaternion q = cos φ + n sin φ it is $\\vec q$ = n sin φ.',
  'glossary.qframe':
    'The q-frame: coordinates in which the axis n of q points along +z and the axis m of p lies in the yz-plane. There q = cos φ + k sin φ. The chapter “Special frames” makes the three turns that lead there; turning space changes no product.',
  'glossary.pframe':
    'The p-frame: the same with the roles exchanged. The axis m of p points along +z and the axis n of q lies in the yz-plane, so p = cos θ + k sin θ.',
  'glossary.p03':
    'p₀₃ = p₀ + k p₃: the (w, z) part of p, a “complex number” with k as its imaginary unit, and |p₀₃| is its length. The rest of p is its (x, y) part p₁₂ = p₁ + k p₂, so that p = p₀₃ + p₁₂ i (6.8).',
  'glossary.theta03':
    'θ₀₃: the angle of p₀₃ in the (w, z) plane, so that p₀₃ = $|p_{03}|\\,e^{k\\theta_{03}}$. It is not θ, the angle of p itself: the two agree only when p has no (x, y) part.',
  'glossary.dot':
    '(u, v) = u₁v₁ + u₂v₂ + u₃v₃: the scalar (dot) product of the vector parts of u and v, also written $\\vec u \\cdot \\vec v$. It is a number, and (v, u) is the same number.',
  'glossary.cross':
    '[u, v]: the vector (cross) product of the vector parts of u and v, also written $\\vec u \\times \\vec v$. It is perpendicular to both, and it changes sign when they swap: [v, u] = −[u, v].',
  // Palette and decimal separator (issue 13): the colour-blind-safe colours and their link value.
  'palette.switch': 'Colour-blind-safe colours',
  'palette.hint':
    'Colours that people with red–green colour blindness can tell apart (Okabe–Ito); every object keeps its label.',
  'url.unknownPalette': 'no such palette',
  // Themes for slides (issue 12): the theme switch, the embed's theme, background and scale.
  'conv.title': 'Conventions',
  'conv.summary': 'Conventions: {order}, {product}, {sense}',
  'conv.order.legend': 'Order of the four numbers',
  'conv.order.wxyz': 'w first (w, x, y, z)',
  'conv.order.xyzw': 'w last (x, y, z, w)',
  'conv.order.short.wxyz': 'w first',
  'conv.order.short.xyzw': 'w last',
  'conv.order.hint':
    'three.js, Unity, gl-matrix and SciPy store w last; Eigen’s constructor takes w first. Only how the numbers are written changes, never the quaternion.',
  'conv.product.legend': 'Product',
  'conv.product.hamilton': 'Hamilton: ij = k',
  'conv.product.jpl': 'JPL: i ⊗ j = −k',
  'conv.product.short.hamilton': 'Hamilton’s product',
  'conv.product.short.jpl': 'JPL’s product',
  'conv.product.hint':
    'JPL’s a ⊗ b is Hamilton’s ba: the same numbers, written in the same order on paper, apply the rotations in the other order. Every library named here multiplies by Hamilton’s rule.',
  'conv.sense.legend': 'Rotation',
  'conv.sense.active': 'Active: the vector turns, q p q⁻¹',
  'conv.sense.passive': 'Passive: the frame turns, q⁻¹ p q',
  'conv.sense.short.active': 'active rotation',
  'conv.sense.short.passive': 'passive rotation',
  'conv.sense.hint':
    'Every library named here rotates actively. Passive gives a vector’s coordinates in the frame that q turns: the active turn by q⁻¹.',
  'conv.check.title': 'Check your library',
  'conv.check.product':
    'Multiply i by j in your library, i on the left (three.js: `i.multiply(j)`, gl-matrix: `quat.multiply(out, i, j)`). If you get the third line, it writes and multiplies quaternions as chosen here; if the sign or the place of w differs, change the choices above.',
  'conv.check.turn': 'Turn x = (1, 0, 0) by q = {q}, 90° about z: here it becomes {result}.',
  'conv.note.jpl':
    'JPL’s product: products are named as JPL writes them, so Hamilton’s qp is p ⊗ q. The numbers are the same.',
  'conv.note.jplHamiltonFormulas': 'This chapter’s formulas and text use Hamilton’s product.',
  'conv.note.passive':
    'Passive: this chapter is drawn actively, the vector turns. The chapter on q p q⁻¹ and the converter turn the frame instead.',
  'theme.label': 'Theme',
  'theme.hint': 'Light for white slides and print; auto follows the system setting.',
  'theme.auto': 'Auto',
  'theme.dark': 'Dark',
  'theme.light': 'Light',
  'share.embedTheme': 'Theme',
  'share.embedTransparent': 'Transparent background (the slide shows through)',
  'share.embedScale': 'Scale for projection',
  'url.unknownTheme': 'no such theme: use {list}',
  'url.unknownBg': 'the background can only be made transparent: bg=transparent',
  // Copy as code (issue 15): the disclosure under a chapter's readouts and its snippet blocks.
  'code.summary': 'Copy as code',
  'code.library': 'Library',
  'code.copy': 'Copy',
  'code.copied': 'Copied',
  'code.copyFailed':
    'The browser does not allow copying here. The code is selected: copy it with Ctrl+C (Cmd+C on a Mac) or from the browser’s menu.',
  'code.playing': 'While the angle plays, the numbers follow it; Copy takes the ones shown.',
  'code.unavailable': 'These numbers cannot be written as code.',
  'code.jpl.product':
    'JPL writes this product p ⊗ q. Every library here multiplies by Hamilton’s rule, so the code computes q p.',
  'code.jpl.rotate':
    'JPL writes this turn q⁻¹ ⊗ p ⊗ q. Every library here multiplies by Hamilton’s rule, so the code turns by q as q p q⁻¹ does.',
  'code.jpl.rotatePassive':
    'JPL writes this turn q ⊗ p ⊗ q⁻¹. Every library here multiplies by Hamilton’s rule, so the code turns by q⁻¹ as q⁻¹ p q does.',
  'code.what.qp': 'The code computes the product q p with the current q and p.',
  'code.what.qpRight':
    'The code computes the product q p with the current q and p: p multiplies q from the right.',
  'code.what.rotate':
    'The code turns the vector part of p by q, as q p q⁻¹ does: by the rotation angle 2φ about n.',
  'code.what.axisAngle':
    'The code builds q from its axis n and the rotation angle 2φ; it gives the q shown above.',
  'code.what.slerp':
    'The code computes slerp(q₀, q₁, t) at the current t, the short way; in it q₀ is q and q₁ is p.',
} as const;

export type CommonKey = keyof typeof commonEn;
