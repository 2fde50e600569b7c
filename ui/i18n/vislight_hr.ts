<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="hr_HR">
<context>
    <name />
    <message>
        <source>◀ Previous</source>
        <translation>◀ Prethodna</translation>
    </message>
    <message>
        <source>The previous lesson</source>
        <translation>Prethodna lekcija</translation>
    </message>
    <message>
        <source>Choose a lesson</source>
        <translation>Odaberi lekciju</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Sljedeća ▶</translation>
    </message>
    <message>
        <source>The next lesson</source>
        <translation>Sljedeća lekcija</translation>
    </message>
    <message>
        <source>Try this</source>
        <translation>Pokušaj</translation>
    </message>
    <message>
        <source>Reset the scene</source>
        <translation>Vrati scenu</translation>
    </message>
    <message>
        <source>Bring back the lesson's own scene</source>
        <translation>Vrati izvornu scenu lekcije</translation>
    </message>
    <message>
        <source>Lesson {0}'s scene</source>
        <translation>Scena lekcije {0}</translation>
    </message>
    <message>
        <source>The lesson's own scene</source>
        <translation>Izvorna scena lekcije</translation>
    </message>
    <message>
        <source>Ticked while the task is met</source>
        <translation>Označeno dok je zadatak ispunjen</translation>
    </message>
    <message>
        <source>show me</source>
        <translation>pokaži</translation>
    </message>
    <message>
        <source>Do this task for me: the edits that meet it, one undo step (Edit &gt; Undo takes them back)</source>
        <translation>Riješi ovaj zadatak umjesto mene: izmjene koje ga ispunjavaju, jedan korak poništavanja (Uređivanje &gt; Poništi ih vraća)</translation>
    </message>
    <message>
        <source>Load the lesson's scene</source>
        <translation>Učitaj scenu lekcije</translation>
    </message>
    <message>
        <source>done before</source>
        <translation>riješeno ranije</translation>
    </message>
    <message>
        <source>Tasks done: {0} of {1}. Lessons done: {2} of {3}.</source>
        <translation>Riješeno zadataka: {0} od {1}. Završeno lekcija: {2} od {3}.</translation>
    </message>
    <message>
        <source>The view shows another scene than the lesson's.</source>
        <translation>Prikaz ne pokazuje scenu lekcije.</translation>
    </message>
    <message>
        <source>At the probed point of object {0}:</source>
        <translation>U točki objekta {0} odabranoj sondom:</translation>
    </message>
    <message>
        <source>At the middle of object {0} (probe a point: View &gt; Probe):</source>
        <translation>U sredini objekta {0} (odaberi točku sondom: Prikaz &gt; Sonda):</translation>
    </message>
    <message>
        <source>Replace the unsaved scene with the lesson's? A copy is kept for recovery.</source>
        <translation type="vanished">Zamijeniti nespremljenu scenu scenom lekcije? Kopija se čuva za oporavak.</translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation>Lekcije</translation>
    </message>
    <message>
        <source>(custom)</source>
        <translation>(vlastiti)</translation>
    </message>
    <message>
        <source>preset</source>
        <translation>gotovi materijal</translation>
    </message>
    <message>
        <source>ka ambient</source>
        <translation>ka okolno</translation>
    </message>
    <message>
        <source>kd diffuse</source>
        <translation>kd difuzno</translation>
    </message>
    <message>
        <source>ks specular</source>
        <translation>ks zrcalno</translation>
    </message>
    <message>
        <source>shininess n</source>
        <translation>sjajnost n</translation>
    </message>
    <message>
        <source>&lt;b&gt;Known failure regimes&lt;/b&gt;</source>
        <translation>&lt;b&gt;Poznati slučajevi neuspjeha&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Error against the exact reference&lt;/b&gt;</source>
        <translation>&lt;b&gt;Pogreška u odnosu na točnu referencu&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Compare now</source>
        <translation>Usporedi sada</translation>
    </message>
    <message>
        <source>live (views up to {0}k px)</source>
        <translation type="vanished">uživo (prikazi do {0}k px)</translation>
    </message>
    <message>
        <source>over the view</source>
        <translation>preko prikaza</translation>
    </message>
    <message>
        <source>draw the heatmap over the 3D view (until it changes)</source>
        <translation>iscrtaj toplinsku kartu preko 3D prikaza (dok se ne promijeni)</translation>
    </message>
    <message>
        <source>STALE: the camera moved since
(Compare again)
</source>
        <translation type="vanished">ZASTARJELO: kamera se pomaknula
(Usporedi ponovno)
</translation>
    </message>
    <message>
        <source>heatmap: vs the exact surface, lit the same way</source>
        <extracomment>the largest view (pixels) for which the error is recomputed after every change the heatmap's choices (shown through tr()): index 0 "same", 1 "correct"</extracomment>
        <translation>karta: prema točnoj plohi, osvijetljenoj na isti način</translation>
    </message>
    <message>
        <source>heatmap: vs the correct lighting</source>
        <translation>karta: prema ispravnom osvjetljenju</translation>
    </message>
    <message>
        <source>the error the heatmap shows: against the exact surface lit the scene's way, or against the correct lighting (inverse-transpose normals)</source>
        <translation>pogreška koju karta prikazuje: prema točnoj plohi osvijetljenoj kao u sceni ili prema ispravnom osvjetljenju (normale inverznom transponiranom)</translation>
    </message>
    <message>
        <source>not measured yet: Compare now</source>
        <translation>još nije izmjereno: Usporedi sada</translation>
    </message>
    <message>
        <source>STALE: the camera moved since
</source>
        <translation>ZASTARJELO: kamera se pomaknula
</translation>
    </message>
    <message>
        <source>STALE: the scene changed since
</source>
        <translation>ZASTARJELO: scena se promijenila
</translation>
    </message>
    <message>
        <source>STALE: the shader snippet changed since
</source>
        <translation>ZASTARJELO: isječak sjenčara se promijenio
</translation>
    </message>
    <message>
        <source>frame time     {0} ms
  mean of {1}   {2} ms
triangles      {3}
shader builds  {4}</source>
        <translation>vrijeme slike  {0} ms
  prosjek {1}    {2} ms
trokuti        {3}
prevođenja     {4}</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nema</translation>
    </message>
    <message>
        <source>  mean {0}  rmse {1}
  p99 {2}  max {3}</source>
        <translation>  srednja {0}  rmse {1}
  p99 {2}  maks {3}</translation>
    </message>
    <message>
        <source>(tessellation, interpolation error):</source>
        <translation>(pogreška teselacije, interpolacije):</translation>
    </message>
    <message>
        <source>pixel ({0}, {1}): not compared</source>
        <translation>piksel ({0}, {1}): nije uspoređen</translation>
    </message>
    <message>
        <source>pixel ({0}, {1}): error {2}/255</source>
        <translation>piksel ({0}, {1}): pogreška {2}/255</translation>
    </message>
    <message>
        <source>view {0}x{1} is large: press Compare now</source>
        <translation type="vanished">prikaz {0}x{1} je velik: pritisni Usporedi sada</translation>
    </message>
    <message>
        <source>no reference: {0}</source>
        <translation>nema reference: {0}</translation>
    </message>
    <message>
        <source>mean {0}  rmse {1}
p99  {2}   max {3}   (1/255, {4} px)</source>
        <translation type="vanished">sred. {0}  rmse {1}
p99  {2}   max {3}   (1/255, {4} px)</translation>
    </message>
    <message>
        <source>show normals as arrows</source>
        <translation>prikaži normale kao strelice</translation>
    </message>
    <message>
        <source>which</source>
        <translation>koje</translation>
    </message>
    <message>
        <source>at</source>
        <translation>na</translation>
    </message>
    <message>
        <source>all (no thinning)</source>
        <translation>sve (bez prorjeđivanja)</translation>
    </message>
    <message>
        <source>pixels between arrows on screen</source>
        <translation>piksela između strelica na zaslonu</translation>
    </message>
    <message>
        <source>spacing (px)</source>
        <translation>razmak (px)</translation>
    </message>
    <message>
        <source>length</source>
        <translation>duljina</translation>
    </message>
    <message>
        <source>colour by angle error</source>
        <translation>boja prema pogrešci kuta</translation>
    </message>
    <message>
        <source>(the arrows overlay, vislight/rendering/arrows.py, is not installed yet: these settings are saved with the scene)</source>
        <translation>(prikaz strelica, vislight/rendering/arrows.py, još nije instaliran: ove se postavke spremaju sa scenom)</translation>
    </message>
    <message>
        <source>drawn</source>
        <translation>iscrtano</translation>
    </message>
    <message>
        <source>{0} arrows</source>
        <translation>{0} strelica</translation>
    </message>
    <message>
        <source>on</source>
        <translation>uključeno</translation>
    </message>
    <message>
        <source>off</source>
        <translation>isključeno</translation>
    </message>
    <message>
        <source>from {0}</source>
        <translation type="vanished">iz smjera {0}</translation>
    </message>
    <message>
        <source>point</source>
        <extracomment>the light types' names, shown through tr()</extracomment>
        <translation>točkasti</translation>
    </message>
    <message>
        <source>directional</source>
        <translation>usmjereni</translation>
    </message>
    <message>
        <source>spot</source>
        <translation>reflektor</translation>
    </message>
    <message>
        <source>along {0}</source>
        <extracomment>the largest direction component the boxes take (a direction need not be unit length)</extracomment>
        <translation>u smjeru {0}</translation>
    </message>
    <message>
        <source>at {0}</source>
        <translation>u {0}</translation>
    </message>
    <message>
        <source>travels along {0}; l = -direction = {1} points towards the light</source>
        <translation>putuje u smjeru {0}; l = -smjer = {1} pokazuje prema izvoru</translation>
    </message>
    <message>
        <source>Add</source>
        <extracomment>the side of a light list's colour swatch, in pixels
----------
an object's colour-by-data fields (a mesh file's array), dropped with the file</extracomment>
        <translation>Dodaj</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Ukloni</translation>
    </message>
    <message>
        <source>solo</source>
        <translation>samo ovo</translation>
    </message>
    <message>
        <source>light the scene with the selected light only (one undo step); off gives every light back its on/off state</source>
        <translation>osvijetli scenu samo odabranim svjetlom (jedan korak za Poništi); isključeno vraća svakom svjetlu njegovo uključeno ili isključeno stanje</translation>
    </message>
    <message>
        <source>type</source>
        <translation>vrsta</translation>
    </message>
    <message>
        <source>position</source>
        <translation>položaj</translation>
    </message>
    <message>
        <source>direction</source>
        <translation>smjer</translation>
    </message>
    <message>
        <source>Ia ambient</source>
        <translation>Ia okolno</translation>
    </message>
    <message>
        <source>Id diffuse</source>
        <translation>Id difuzno</translation>
    </message>
    <message>
        <source>Is specular</source>
        <translation>Is zrcalno</translation>
    </message>
    <message>
        <source>attenuation</source>
        <translation>prigušenje</translation>
    </message>
    <message>
        <source>no more lights: a scene holds at most {0} (our shader's light arrays, as OpenGL's GL_MAX_LIGHTS and VTK's lights)</source>
        <translation>nema više svjetala: scena ima najviše {0} (toliko drže nizovi svjetala našeg programa za sjenčanje, kao OpenGL-ov GL_MAX_LIGHTS i svjetla VTK-a)</translation>
    </message>
    <message>
        <source>add a light, apart from the others and dimmed: a fill on the other side, then a rim behind, then where the others leave room</source>
        <translation>dodaj svjetlo, odmaknuto od ostalih i prigušeno: popunjavajuće s druge strane, zatim rubno iza, zatim gdje ostala ostavljaju mjesta</translation>
    </message>
    <message>
        <source>attenuation kc kl kq</source>
        <translation type="vanished">prigušenje kc kl kq</translation>
    </message>
    <message>
        <source>spot cutoff</source>
        <translation>kut reflektora</translation>
    </message>
    <message>
        <source>spot exponent</source>
        <translation>eksponent reflektora</translation>
    </message>
    <message>
        <source>light model</source>
        <translation>model osvjetljavanja</translation>
    </message>
    <message>
        <source>global ambient</source>
        <translation>globalna okolna</translation>
    </message>
    <message>
        <source>local viewer (off: at infinity)</source>
        <translation>lokalni promatrač</translation>
    </message>
    <message>
        <source>two-sided</source>
        <translation>dvostrano</translation>
    </message>
    <message>
        <source>Load mesh...</source>
        <translation>Učitaj mrežu...</translation>
    </message>
    <message>
        <source>shape</source>
        <translation>oblik</translation>
    </message>
    <message>
        <source>visible</source>
        <translation>vidljiv</translation>
    </message>
    <message>
        <source>center</source>
        <translation>središte</translation>
    </message>
    <message>
        <source>radius</source>
        <translation>polumjer</translation>
    </message>
    <message>
        <source>height</source>
        <translation>visina</translation>
    </message>
    <message>
        <source>tube radius</source>
        <translation>polumjer cijevi</translation>
    </message>
    <message>
        <source>size</source>
        <translation>veličina</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>resolution</source>
        <translation>broj segmenata</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>normale</translation>
    </message>
    <message>
        <source>cone apex</source>
        <translation>vrh stošca</translation>
    </message>
    <message>
        <source>mesh file</source>
        <translation>datoteka mreže</translation>
    </message>
    <message>
        <source>(hidden)</source>
        <translation>(skriven)</translation>
    </message>
    <message>
        <source>(chose {0})</source>
        <translation>(odabrano {0})</translation>
    </message>
    <message>
        <source>Load a mesh</source>
        <translation>Učitaj mrežu</translation>
    </message>
    <message>
        <source>all objects</source>
        <translation>svi objekti</translation>
    </message>
    <message>
        <source>this object</source>
        <translation>ovaj objekt</translation>
    </message>
    <message>
        <source>edit the scene's [shading], or the current object's override</source>
        <translation type="vanished">uređuj [shading] scene ili vlastitu postavku odabranog objekta</translation>
    </message>
    <message>
        <source>applies to</source>
        <translation>odnosi se na</translation>
    </message>
    <message>
        <source>model</source>
        <translation>model</translation>
    </message>
    <message>
        <source>interpolation</source>
        <translation>interpolacija</translation>
    </message>
    <message>
        <source>terms</source>
        <translation>članovi</translation>
    </message>
    <message>
        <source>normal matrix</source>
        <translation>matrica normala</translation>
    </message>
    <message>
        <source>(it overrides {0})</source>
        <translation>(zadaje sam: {0})</translation>
    </message>
    <message>
        <source>not for every object: </source>
        <translation>ne za svaki objekt: </translation>
    </message>
    <message>
        <source>{0} keeps its own {1}</source>
        <translation>{0} zadržava vlastito: {1}</translation>
    </message>
    <message>
        <source>applies to every object</source>
        <translation>vrijedi za svaki objekt</translation>
    </message>
    <message>
        <source>objects {0} override some of these</source>
        <translation type="vanished">objekti {0} neke od ovih postavki zadaju sami</translation>
    </message>
    <message>
        <source>scale</source>
        <extracomment>rotation sliders: degrees per pixel of a drag (the slider's width would be ~2.4 deg/px)</extracomment>
        <translation>skaliranje</translation>
    </message>
    <message>
        <source>shear</source>
        <translation>smicanje</translation>
    </message>
    <message>
        <source>rotate {0}</source>
        <translation>rotacija {0}</translation>
    </message>
    <message>
        <source>translate</source>
        <translation>pomak</translation>
    </message>
    <message>
        <source>Reset transform</source>
        <translation>Vrati transformaciju</translation>
    </message>
    <message>
        <source>angle error: {0}</source>
        <translation>pogreška kuta: {0}</translation>
    </message>
    <message>
        <source>max angle error of the normals
(vs its faces' normals; no exact surface)
  model matrix M      {0} deg
  inverse transpose   {1} deg</source>
        <translation>najveća pogreška kuta normala
(prema normalama trokuta; nema točne plohe)
  matrica modela M    {0} deg
  inverzna transp.    {1} deg</translation>
    </message>
    <message>
        <source>max angle error of the normals
(vs the exact surface; vislight normals)
  model matrix M      {0} deg
  inverse transpose   {1} deg</source>
        <translation>najveća pogreška kuta normala
(prema točnoj plohi; vislight normals)
  matrica modela M    {0} deg
  inverzna transp.    {1} deg</translation>
    </message>
    <message>
        <source>orthogonal (up to a uniform scale)</source>
        <translation>ortogonalna (do na jednoliko skaliranje)</translation>
    </message>
    <message>
        <source>mirrors</source>
        <translation>zrcali</translation>
    </message>
    <message>
        <source>flattens (rank {0})</source>
        <translation>spljošćuje (rang {0})</translation>
    </message>
    <message>
        <source>non-orthogonal: normals need the inverse transpose</source>
        <translation>neortogonalna: normale trebaju inverznu transponiranu</translation>
    </message>
    <message>
        <source>det {0}, condition {1}, {2}</source>
        <translation>det {0}, uvjetovanost {1}, {2}</translation>
    </message>
    <message>
        <source>e.g. show the lighting as a negative:</source>
        <extracomment>the snippet box's first text: a GLSL comment, in the GUI's language (the code stays)</extracomment>
        <translation>npr. prikaži osvjetljenje kao negativ:</translation>
    </message>
    <message>
        <source>Apply snippet</source>
        <translation>Primijeni isječak</translation>
    </message>
    <message>
        <source>Remove snippet</source>
        <translation>Ukloni isječak</translation>
    </message>
    <message>
        <source>Snippet</source>
        <translation>Isječak</translation>
    </message>
    <message>
        <source>Our GLSL</source>
        <translation>Naš GLSL</translation>
    </message>
    <message>
        <source>VTK vertex</source>
        <translation>VTK vrh</translation>
    </message>
    <message>
        <source>VTK fragment</source>
        <translation>VTK fragment</translation>
    </message>
    <message>
        <source>(not rendered yet)</source>
        <translation>(još nije iscrtano)</translation>
    </message>
    <message>
        <source>line {0} of the snippet</source>
        <translation>redak {0} isječka</translation>
    </message>
    <message>
        <source>the shader</source>
        <translation>program za sjenčanje</translation>
    </message>
    <message>
        <source>compile error at {0}: {1}
(the last good shader stays)</source>
        <translation>pogreška prevođenja: {0}: {1}
(ostaje zadnji ispravni program)</translation>
    </message>
    <message>
        <source>compiled and applied</source>
        <translation>preveden i primijenjen</translation>
    </message>
    <message>
        <source>no snippet</source>
        <translation>nema isječka</translation>
    </message>
    <message>
        <source>pick a colour</source>
        <extracomment>slider positions between the ends of a QtSliderEdit's range value change per pixel of a mouse drag (None: Qt's, the slider's width spans the range)</extracomment>
        <translation>odaberi boju</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Boja</translation>
    </message>
    <message>
        <source>in a scene file: "{0}"</source>
        <translation>u datoteci scene: "{0}"</translation>
    </message>
    <message>
        <source>object {0} ({1})   [{2}]</source>
        <extracomment>changes that leave the probed surface point where it is: the same point is lit again the width of the terms table's row names (``" Is ks (r.v)^n"``)</extracomment>
        <translation>objekt {0} ({1})   [{2}]</translation>
    </message>
    <message>
        <source>shininess n = {0}</source>
        <translation>sjajnost n = {0}</translation>
    </message>
    <message>
        <source>(Gouraud: lit at the triangle's vertices,
the colours interpolated)</source>
        <translation>(Gouraud: osvijetljeni vrhovi trokuta,
boje interpolirane)</translation>
    </message>
    <message>
        <source>sum</source>
        <translation>zbroj</translation>
    </message>
    <message>
        <source>on screen</source>
        <translation>na zaslonu</translation>
    </message>
    <message>
        <source>light {0} ({1}): n.l = {2}</source>
        <translation>svjetlo {0} ({1}): n.l = {2}</translation>
    </message>
    <message>
        <source>att = {0}  spot = {1}</source>
        <translation>prig. = {0}  refl. = {1}</translation>
    </message>
    <message>
        <source>l = unit(-direction) = {0}</source>
        <translation>l = jed(-smjer) = {0}</translation>
    </message>
    <message>
        <source>light {0}</source>
        <translation>svjetlo {0}</translation>
    </message>
    <message>
        <source>the factors:</source>
        <translation>faktori:</translation>
    </message>
    <message>
        <source>object {0} ({1}) at p = {2}   [{3}]</source>
        <translation type="vanished">objekt {0} ({1}) u p = {2}   [{3}]</translation>
    </message>
    <message>
        <source>n.l = {0}   r.v = {1}   shininess n = {2}</source>
        <translation type="vanished">n.l = {0}   r.v = {1}   sjajnost n = {2}</translation>
    </message>
    <message>
        <source>(infinite viewer)</source>
        <translation>(promatrač u beskonačnosti)</translation>
    </message>
    <message>
        <source>light {0} ({1}): n.l = {2}  att = {3}  spot = {4}</source>
        <translation type="vanished">svjetlo {0} ({1}): n.l = {2}  prig. = {3}  refl. = {4}</translation>
    </message>
    <message>
        <source>(no light on)</source>
        <translation>(nijedno svjetlo nije uključeno)</translation>
    </message>
    <message>
        <source>(Gouraud: lit at the triangle's vertices, the colours interpolated)</source>
        <translation type="vanished">(Gouraud: osvijetljeni vrhovi trokuta, boje interpolirane)</translation>
    </message>
    <message>
        <source>in the pane "{0}"</source>
        <translation>u oknu „{0}“</translation>
    </message>
    <message>
        <source>probe mode: click the surface (P); n white, l yellow, r cyan, v magenta</source>
        <translation type="vanished">sonda: klikni na plohu (P); n bijela, l žuta, r cijan, v magenta</translation>
    </message>
    <message>
        <source>(no point probed)</source>
        <translation>(nijedna točka nije odabrana sondom)</translation>
    </message>
    <message>
        <source>(missed: no surface there)</source>
        <translation>(promašaj: tamo nema plohe)</translation>
    </message>
    <message>
        <source>In the view:</source>
        <extracomment>what the mouse does in the view (Help &gt; Keyboard shortcuts, after the menus' keys)</extracomment>
        <translation>U prikazu:</translation>
    </message>
    <message>
        <source>  left drag   rotate</source>
        <translation>  lijevo povlačenje   okretanje</translation>
    </message>
    <message>
        <source>  wheel       zoom</source>
        <translation>  kotačić     zumiranje</translation>
    </message>
    <message>
        <source>  shift drag  pan</source>
        <translation>  shift + povlačenje   pomicanje</translation>
    </message>
    <message>
        <source>  click an object   select it</source>
        <translation>  klik na objekt   odabir</translation>
    </message>
    <message>
        <source>  drag a light's disk   move the light (a directional one: round the scene)</source>
        <translation>  povlačenje diska svjetla   pomicanje svjetla (usmjerenog: oko scene)</translation>
    </message>
    <message>
        <source>  drag a spot's orange disk   aim the spot</source>
        <translation>  povlačenje narančastog diska reflektora   usmjeravanje reflektora</translation>
    </message>
    <message>
        <source>  click (probe mode, P)   the equation's terms at that point</source>
        <translation>  klik (način sonde, P)   članovi jednadžbe u toj točki</translation>
    </message>
    <message>
        <source>Distance attenuation, 1 / (kc + kl d + kq d^2)</source>
        <extracomment>the longest description File &gt; Open example shows (longer ones end at a clause) each shipped scene's description (:func:`scene_description` of its file), written here so that the translation tools find them; a test keeps them equal to the files'</extracomment>
        <translation>Slabljenje s udaljenošću, 1 / (kc + kl d + kq d^2)</translation>
    </message>
    <message>
        <source>resolution = "auto": vislight picks the coarsest tessellation whose error against…</source>
        <translation>resolution = "auto": vislight bira najgrublju mrežu čija pogreška u odnosu na referencu…</translation>
    </message>
    <message>
        <source>A cone: the side normal follows the slope; at the apex the normal is not unique</source>
        <translation>Stožac: normala plašta prati nagib; u vrhu normala nije jednoznačna</translation>
    </message>
    <message>
        <source>A cylinder: radial normals on the side, axial on the caps (rim vertices duplicated)</source>
        <translation>Valjak: radijalne normale na plaštu, osne na bazama (vrhovi ruba udvostručeni)</translation>
    </message>
    <message>
        <source>The default scene: one sphere, lit by a point light with the corrected Phong model</source>
        <translation>Zadana scena: jedna kugla, točkasti izvor svjetla, ispravljeni Phongov model</translation>
    </message>
    <message>
        <source>A sphere scaled (1, 1, 3): an ellipsoid</source>
        <translation>Kugla skalirana s (1, 1, 3): elipsoid</translation>
    </message>
    <message>
        <source>The lecture's shaders beside the corrected Phong model, on two stretched spheres</source>
        <translation>Sjenčari iz predavanja uz ispravljeni Phongov model, na dvije izdužene kugle</translation>
    </message>
    <message>
        <source>A narrow spot light on a plane: per fragment (left) against per vertex (right)</source>
        <translation>Uski reflektor na ravnini: po fragmentu (lijevo) i po vrhu (desno)</translation>
    </message>
    <message>
        <source>Three-point lighting: a warm key light</source>
        <translation>Osvjetljenje u tri točke: toplo glavno svjetlo</translation>
    </message>
    <message>
        <source>Flat | Gouraud | Phong: the same coarse sphere (16 segments) shaded three ways</source>
        <translation>ravno | Gouraud | Phong: ista gruba kugla (16 segmenata) sjenčana na tri načina</translation>
    </message>
    <message>
        <source>Open e&amp;xample</source>
        <translation>Otvori pri&amp;mjer</translation>
    </message>
    <message>
        <source>Export &amp;window as PNG...</source>
        <translation>Izvezi &amp;prozor kao PNG...</translation>
    </message>
    <message>
        <source>About vislight</source>
        <translation>O programu vislight</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>Vrati &amp;raspored</translation>
    </message>
    <message>
        <source>cannot redo: {0}</source>
        <translation type="vanished">ne mogu ponoviti: {0}</translation>
    </message>
    <message>
        <source>the ambient term Ia ka</source>
        <translation>okolni član Ia ka</translation>
    </message>
    <message>
        <source>the lecture model uses kd for the highlight, not ks</source>
        <translation>model iz predavanja za odsjaj koristi kd, a ne ks</translation>
    </message>
    <message>
        <source>&amp;Split view</source>
        <translation>Po&amp;dijeljeni prikaz</translation>
    </message>
    <message>
        <source>a named material (ka, kd, ks and n together) from data/materials.toml</source>
        <translation>imenovani materijal (ka, kd, ks i n zajedno) iz data/materials.toml</translation>
    </message>
    <message>
        <source>the way the directional light travels, or a spot's axis (need not be unit length); l = -direction points towards the light</source>
        <translation>smjer kojim putuje svjetlost usmjerenog izvora ili os reflektora (ne mora biti jedinične duljine); l = -smjer pokazuje prema izvoru</translation>
    </message>
    <message>
        <source>kc, kl, kq: Id and Is are divided by kc + kl d + kq d^2 (d: the distance to the light)</source>
        <translation>kc, kl, kq: Id i Is dijele se s kc + kl d + kq d^2 (d: udaljenost do izvora)</translation>
    </message>
    <message>
        <source>a spot light lights only within this angle of its direction</source>
        <translation>reflektor svijetli samo unutar ovog kuta oko svog smjera</translation>
    </message>
    <message>
        <source>a spot light's fall-off towards its cutoff: (spot direction . -l)^e</source>
        <translation>slabljenje reflektora prema rubu: (smjer reflektora . -l)^e</translation>
    </message>
    <message>
        <source>an ambient intensity added for every object (times ka)</source>
        <translation>okolni intenzitet dodan svakom objektu (puta ka)</translation>
    </message>
    <message>
        <source>on: v points to the camera from each point; off: v is the same everywhere (the viewer at infinity)</source>
        <translation>uključeno: v pokazuje prema kameri iz svake točke; isključeno: v je svugdje isti (promatrač u beskonačnosti)</translation>
    </message>
    <message>
        <source>light the back faces too, with the normal flipped</source>
        <translation>osvijetli i stražnje strane, s obrnutom normalom</translation>
    </message>
    <message>
        <source>All terms are off: I = 0 everywhere (turn a term on in Shading)</source>
        <extracomment>what the view says when nothing can be lit</extracomment>
        <translation>Svi su članovi isključeni: I = 0 svugdje (uključi neki član u ploči Sjenčanje)</translation>
    </message>
    <message>
        <source>Material</source>
        <translation>Materijal</translation>
    </message>
    <message>
        <source>Vectors</source>
        <translation>Vektori</translation>
    </message>
    <message>
        <source>a left click on an object shows n, l, r, v there and the terms of I = Ia ka + Id kd (n.l) + Is ks (r.v)^n</source>
        <translation>lijevi klik na objekt pokazuje n, l, r, v u toj točki i članove od I = Ia ka + Id kd (n.l) + Is ks (r.v)^n</translation>
    </message>
    <message>
        <source>point: l points from the surface to the light's position; directional: l is the same everywhere</source>
        <translation>point: l pokazuje od plohe prema položaju izvora; directional: l je svugdje isti</translation>
    </message>
    <message>
        <source>the shear part of the model matrix M (xy, xz, yz)</source>
        <translation>dio matrice modela M koji smiče (xy, xz, yz)</translation>
    </message>
    <message>
        <source>Apply to every object (clear overrides)</source>
        <translation>Primijeni na sve objekte (ukloni vlastite postavke)</translation>
    </message>
    <message>
        <source>single</source>
        <translation>jedan prikaz</translation>
    </message>
    <message>
        <source>which terms of I = Ia ka + Id kd (n.l) + Is ks (r.v)^n are added</source>
        <translation>koji se članovi od I = Ia ka + Id kd (n.l) + Is ks (r.v)^n zbrajaju</translation>
    </message>
    <message>
        <source>&amp;Messages</source>
        <translation type="vanished">&amp;Poruke</translation>
    </message>
    <message>
        <source>Probe</source>
        <translation>Sonda</translation>
    </message>
    <message>
        <source>&amp;Probe a point (click the surface)</source>
        <translation>&amp;Sonda: točka plohe (klikni na plohu)</translation>
    </message>
    <message>
        <source>the diffuse term Id kd (n.l)</source>
        <translation>difuzni član Id kd (n.l)</translation>
    </message>
    <message>
        <source>Id: the light's diffuse intensity, in Id kd (n.l)</source>
        <translation>Id: difuzni intenzitet izvora, u Id kd (n.l)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>Poni&amp;šti</translation>
    </message>
    <message>
        <source>Export the chart</source>
        <translation>Izvezi graf</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>bez naslova</translation>
    </message>
    <message>
        <source>&amp;About vislight</source>
        <translation>&amp;O programu vislight</translation>
    </message>
    <message>
        <source>Specular lobe</source>
        <translation>Zrcalna latica</translation>
    </message>
    <message>
        <source>Export the window</source>
        <translation>Izvezi prozor</translation>
    </message>
    <message>
        <source>probe mode (P): click the surface</source>
        <extracomment>probe arrows are this long on screen, in pixels, whatever the zoom</extracomment>
        <translation>sonda (P): klikni na plohu</translation>
    </message>
    <message>
        <source>model | inverse transpose</source>
        <translation type="vanished">model | inverzna transponirana</translation>
    </message>
    <message>
        <source>error: {0}</source>
        <translation type="vanished">pogreška: {0}</translation>
    </message>
    <message>
        <source>cannot open {0}: see docs/gui.md</source>
        <translation type="vanished">ne mogu otvoriti {0}: vidi docs/gui.md</translation>
    </message>
    <message>
        <source>Save the scene</source>
        <translation>Spremi scenu</translation>
    </message>
    <message>
        <source>the shape's radius</source>
        <translation>polumjer oblika</translation>
    </message>
    <message>
        <source>saved {0}</source>
        <translation>spremljeno {0}</translation>
    </message>
    <message>
        <source>(no label)</source>
        <translation>(bez imena)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Izlaz</translation>
    </message>
    <message>
        <source>the specular term Is ks (r.v)^n</source>
        <translation>zrcalni član Is ks (r.v)^n</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Prikaz</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Spremi</translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation>Mjerenja</translation>
    </message>
    <message>
        <source>first frame after {0} s</source>
        <translation type="vanished">prva slika nakon {0} s</translation>
    </message>
    <message>
        <source>where the transformed object is placed</source>
        <translation>gdje se transformirani objekt smješta</translation>
    </message>
    <message>
        <source>the direction the directional light shines from (l)</source>
        <translation type="vanished">smjer iz kojeg svijetli usmjereni izvor (l)</translation>
    </message>
    <message>
        <source>&amp;Lessons</source>
        <translation>&amp;Lekcije</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Prečaci tipkovnice</translation>
    </message>
    <message>
        <source>the lecture model uses 0.5 kd, not the light's colour</source>
        <translation>model iz predavanja koristi 0.5 kd, a ne boju svjetla</translation>
    </message>
    <message>
        <source>Ia: the ambient light intensity (per RGB channel), in Ia ka</source>
        <translation>Ia: intenzitet okolne svjetlosti (po RGB kanalu), u Ia ka</translation>
    </message>
    <message>
        <source>n: the shininess exponent in (r.v)^n (Blinn-Phong: (n.h)^n); larger n, a smaller, sharper highlight</source>
        <translation>n: eksponent sjajnosti u (r.v)^n (Blinn-Phong: (n.h)^n); veći n, manji i oštriji odsjaj</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation type="vanished">&amp;O programu</translation>
    </message>
    <message>
        <source>cannot save {0}: {1}</source>
        <translation>ne mogu spremiti {0}: {1}</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Pomoć</translation>
    </message>
    <message>
        <source>Open a scene</source>
        <translation>Otvori scenu</translation>
    </message>
    <message>
        <source>rotate y</source>
        <translation type="vanished">rotacija y</translation>
    </message>
    <message>
        <source>translation (part of M; does not change normals)</source>
        <translation>pomak (dio M; ne mijenja normale)</translation>
    </message>
    <message>
        <source>the lecture model fixes the exponent at n = 8</source>
        <translation>model iz predavanja ima stalni eksponent n = 8</translation>
    </message>
    <message>
        <source>Export the specular lobe &amp;chart...</source>
        <translation>Izvezi &amp;graf zrcalne latice...</translation>
    </message>
    <message>
        <source>the highlight of {0}</source>
        <translation>odsjaj objekta {0}</translation>
    </message>
    <message>
        <source>restored {0}</source>
        <translation>vraćeno {0}</translation>
    </message>
    <message>
        <source>New</source>
        <translation type="vanished">Nova</translation>
    </message>
    <message>
        <source>opened {0}{1}</source>
        <translation>otvoreno {0}{1}</translation>
    </message>
    <message>
        <source>Normals</source>
        <translation>Normale</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Uređivanje</translation>
    </message>
    <message>
        <source>remove the objects' own shading settings, so the scene's [shading] applies to all of them</source>
        <translation>ukloni vlastite postavke sjenčanja objekata, tako da [shading] scene vrijedi za sve</translation>
    </message>
    <message>
        <source>cannot undo: {0}</source>
        <translation type="vanished">ne mogu poništiti: {0}</translation>
    </message>
    <message>
        <source>flat | Gouraud | Phong</source>
        <extracomment>mode -&gt; [(pane title, shading fields forced on every object)]; names shown through tr()</extracomment>
        <translation>ravno | Gouraud | Phong</translation>
    </message>
    <message>
        <source>flat</source>
        <translation>ravno (flat)</translation>
    </message>
    <message>
        <source>Gouraud (vertex)</source>
        <translation>Gouraud (vertex)</translation>
    </message>
    <message>
        <source>Phong (fragment)</source>
        <translation>Phong (fragment)</translation>
    </message>
    <message>
        <source>lecture's shaders</source>
        <translation>programi iz predavanja</translation>
    </message>
    <message>
        <source>corrected Phong</source>
        <translation>ispravljeni Phong</translation>
    </message>
    <message>
        <source>model | inverse-transpose</source>
        <translation>model | inverzna transponirana</translation>
    </message>
    <message>
        <source>normals by M</source>
        <translation>normale matricom M</translation>
    </message>
    <message>
        <source>normals by inverse transpose</source>
        <translation>normale inverznom transponiranom</translation>
    </message>
    <message>
        <source>the scale part of the model matrix M</source>
        <translation>dio matrice modela M koji skalira</translation>
    </message>
    <message>
        <source>phong: (r.v)^n; blinn-phong: (n.h)^n; lambert: no specular term; lecture: the lecture's formula as written (n = 8, no ambient term)</source>
        <translation>phong: (r.v)^n; blinn-phong: (n.h)^n; lambert: bez zrcalnog člana; lecture: formula iz predavanja kako je napisana (n = 8, bez okolnog člana)</translation>
    </message>
    <message>
        <source>segments around the shape: fewer, a coarser mesh (Gouraud and flat show it)</source>
        <translation>broj segmenata oko oblika: manje, grublja mreža (Gouraud i flat to pokazuju)</translation>
    </message>
    <message>
        <source>arrows: n white, l yellow, r cyan, v magenta</source>
        <translation>strelice: n bijela, l žuta, r cijan, v magenta</translation>
    </message>
    <message>
        <source>all objects: the scene's [shading]; this object: the selected object's override (objects that override a field keep their own value)</source>
        <translation>svi objekti: [shading] scene; ovaj objekt: vlastita postavka odabranog objekta (objekti koji zadaju neko polje zadržavaju svoju vrijednost)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Ponovi</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nova</translation>
    </message>
    <message>
        <source>the Lambert model has no specular term</source>
        <translation>Lambertov model nema zrcalni član</translation>
    </message>
    <message>
        <source>&amp;Documentation</source>
        <translation>&amp;Dokumentacija</translation>
    </message>
    <message>
        <source>Transform</source>
        <translation>Transformacija</translation>
    </message>
    <message>
        <source>Shading</source>
        <translation>Sjenčanje</translation>
    </message>
    <message>
        <source>Export the view</source>
        <translation>Izvezi prikaz</translation>
    </message>
    <message>
        <source>Export &amp;view as PNG...</source>
        <translation>Izvezi &amp;prikaz kao PNG...</translation>
    </message>
    <message>
        <source>kd: the material's diffuse coefficient (per RGB channel), in Id kd (n.l)</source>
        <translation>kd: koeficijent difuzne refleksije materijala (po RGB kanalu), u Id kd (n.l)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Otvori &amp;nedavno</translation>
    </message>
    <message>
        <source>{0} ms   {1} triangles   {2} shader builds</source>
        <translation>{0} ms   {1} trokuta   {2} prevođenja</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>&amp;Otvori...</translation>
    </message>
    <message>
        <source>nothing to redo</source>
        <translation>nema se što ponoviti</translation>
    </message>
    <message>
        <source>choose the fewest segments that keep the shading error under the tolerance</source>
        <translation>odaberi najmanje segmenata uz koje pogreška sjenčanja ostaje ispod dopuštene</translation>
    </message>
    <message>
        <source>rotate x</source>
        <translation type="vanished">rotacija x</translation>
    </message>
    <message>
        <source>how normals n are transformed: the inverse transpose of M (correct), or M itself (the naive choice, wrong under non-uniform scale and shear)</source>
        <translation>kako se transformiraju normale n: inverznom transponiranom matricom od M (ispravno) ili samom M (naivno, pogrešno pri nejednakom skaliranju i smicanju)</translation>
    </message>
    <message>
        <source>Save &amp;as...</source>
        <translation>Spremi &amp;kao...</translation>
    </message>
    <message>
        <source>editing {0}</source>
        <translation>uređuje se {0}</translation>
    </message>
    <message>
        <source>lecture | corrected</source>
        <translation>predavanje | ispravljeno</translation>
    </message>
    <message>
        <source>rotate z</source>
        <translation type="vanished">rotacija z</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Prečaci tipkovnice</translation>
    </message>
    <message>
        <source>Split view</source>
        <translation type="vanished">Podijeljeni prikaz</translation>
    </message>
    <message>
        <source>the point light's position (l = unit(light - p))</source>
        <translation>položaj točkastog izvora (l = unit(izvor - p))</translation>
    </message>
    <message>
        <source>cannot restore {0}: {1}</source>
        <translation type="vanished">ne mogu vratiti {0}: {1}</translation>
    </message>
    <message>
        <source>rotation about this axis, in degrees (part of M)</source>
        <translation>rotacija oko ove osi, u stupnjevima (dio M)</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Poruke</translation>
    </message>
    <message>
        <source>editing {0}'s own shading</source>
        <translation>uređuju se vlastite postavke sjenčanja objekta {0}</translation>
    </message>
    <message>
        <source>PNG images (*.png);;SVG (*.svg);;PDF (*.pdf)</source>
        <translation>PNG slike (*.png);;SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>&amp;Vrati kameru</translation>
    </message>
    <message>
        <source>Shader</source>
        <translation>Program za sjenčanje</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <extracomment>the questions and answers of the "unsaved changes" dialogs (one place, for tr()) the dialogs' texts, marked for lupdate here and translated where they are shown</extracomment>
        <translation>Nespremljene promjene</translation>
    </message>
    <message>
        <source>{name} has unsaved changes.
{action} replaces them.</source>
        <translation>{name} ima nespremljene promjene.
{action} ih zamjenjuje.</translation>
    </message>
    <message>
        <source>Save them first, discard them, or cancel and keep working?</source>
        <translation>Spremiti ih najprije, odbaciti ih ili odustati i nastaviti s radom?</translation>
    </message>
    <message>
        <source>Opening {path}</source>
        <translation>Otvaranje datoteke {path}</translation>
    </message>
    <message>
        <source>Opening another scene</source>
        <translation>Otvaranje druge scene</translation>
    </message>
    <message>
        <source>A new scene</source>
        <translation>Nova scena</translation>
    </message>
    <message>
        <source>Quitting vislight</source>
        <translation>Izlazak iz programa vislight</translation>
    </message>
    <message>
        <source>The untitled scene</source>
        <translation>Neimenovana scena</translation>
    </message>
    <message>
        <source>the untitled scene</source>
        <translation>neimenovanu scenu</translation>
    </message>
    <message>
        <source>Restore unsaved work</source>
        <translation>Vraćanje nespremljenog rada</translation>
    </message>
    <message>
        <source>Restore {what}?</source>
        <translation>Vratiti {what}?</translation>
    </message>
    <message>
        <source>It replaces {current} in this window (no file is changed until you save). Declining forgets the kept copy.</source>
        <translation>Zamjenjuje {current} u ovom prozoru (nijedna se datoteka ne mijenja dok ne spremite). Odbijanjem se spremljena kopija zaboravlja.</translation>
    </message>
    <message>
        <source>unsaved changes to {what} from {when}</source>
        <translation>nespremljene promjene ({what}, {when})</translation>
    </message>
    <message>
        <source>an untitled scene</source>
        <translation>neimenovana scena</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Vrati</translation>
    </message>
    <message>
        <source>Discard the copy</source>
        <translation>Odbaci kopiju</translation>
    </message>
    <message>
        <source>Discarded, they stay one Undo away, and a copy is kept for recovery.</source>
        <translation>Odbačene ostaju dostupne jednim Poništi, a kopija se čuva za oporavak.</translation>
    </message>
    <message>
        <source>error (deg)</source>
        <translation>pogreška (°)</translation>
    </message>
    <message>
        <source>Lobe</source>
        <extracomment>the left column: what the scene is and how it is lit, one panel at a time (each gets the column's whole height: nothing cut off at 1024x700); the right column: the transform and the measures above, the lobe below (the probe's vector figure behind it); the probe's table and the shader editor in a short strip under the view docks that share one place as tabs (the first is the group's anchor) the tab in front of each group at a first start the left column's width at a first start (the Light panel's rows need about 352 px) a window shorter than this (px) gets the compact layout the dock tabs' side padding (px) the smallest 3D view (px) the layout keeps at 1024x700 (docs/gui.md promises it) the Lessons dock's width: the most it takes, the least where the window is narrow a short window: the Transform panel and the lobe do not both fit the right column's height (the lobe joins the right tabs), and the strip under the view is too short for the probe's point and terms (about 20 lines in a column 360 px wide: it joins the left); the vector figure, a fifth tab the right column has no width for, takes the probe's place under the view (beside the shader editor)</extracomment>
        <translation>Latica</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datoteka</translation>
    </message>
    <message>
        <source>editing the shading of all objects</source>
        <translation>uređuje se sjenčanje svih objekata</translation>
    </message>
    <message>
        <source>preview</source>
        <translation>pregled</translation>
    </message>
    <message>
        <source>nothing to undo</source>
        <translation>nema se što poništiti</translation>
    </message>
    <message>
        <source>Restore {0}?</source>
        <translation type="vanished">Vratiti {0}?</translation>
    </message>
    <message>
        <source>ks: the material's specular coefficient (per RGB channel), in Is ks (r.v)^n</source>
        <translation>ks: koeficijent zrcalne refleksije materijala (po RGB kanalu), u Is ks (r.v)^n</translation>
    </message>
    <message>
        <source>Is: the light's specular intensity, in Is ks (r.v)^n</source>
        <translation>Is: zrcalni intenzitet izvora, u Is ks (r.v)^n</translation>
    </message>
    <message>
        <source>warning: {0}</source>
        <translation type="vanished">upozorenje: {0}</translation>
    </message>
    <message>
        <source>label</source>
        <translation>ime</translation>
    </message>
    <message>
        <source>a name for the object, shown in the list and in the view</source>
        <translation>ime objekta, prikazano u popisu i u prikazu</translation>
    </message>
    <message>
        <source>the lecture model has no ambient term</source>
        <extracomment>model -&gt; control -&gt; why the model ignores it</extracomment>
        <translation>model iz predavanja nema okolni član</translation>
    </message>
    <message>
        <source>flat: one normal per face; vertex: lit at the vertices (Gouraud), colours interpolated; fragment: normals interpolated, lit per pixel (Phong shading)</source>
        <translation>flat: jedna normala po trokutu; vertex: osvjetljavanje u vrhovima (Gouraud), boje se interpoliraju; fragment: normale se interpoliraju, osvjetljavanje po pikselu (Phongovo sjenčanje)</translation>
    </message>
    <message>
        <source>Object &amp;labels in the view</source>
        <translation>&amp;Imena objekata u prikazu</translation>
    </message>
    <message>
        <source>Scene</source>
        <extracomment>the docks' names (keys of ``DockLayout.docks``), shown through tr()</extracomment>
        <translation>Scena</translation>
    </message>
    <message>
        <source>analytic: exact normals of the shape; computed: averaged from the faces; file: the mesh file's own</source>
        <translation>analytic: točne normale oblika; computed: usrednjene iz trokuta; file: normale iz datoteke mreže</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>Svjetlo</translation>
    </message>
    <message>
        <source>vislight: a lab for the Phong illumination model.
Our GLSL lighting in VTK, exact reference renders, normals and transforms.</source>
        <translation type="vanished">vislight: laboratorij za Phongov model osvjetljavanja.
Naše GLSL osvjetljavanje u VTK-u, točne referentne slike, normale i transformacije.</translation>
    </message>
    <message>
        <source>cannot keep a recovery copy: {0}</source>
        <translation>ne mogu sačuvati kopiju za oporavak: {0}</translation>
    </message>
    <message>
        <source>ka: the material's ambient coefficient (per RGB channel), in Ia ka</source>
        <extracomment>control -&gt; tooltip naming its symbol in the lecture's equation</extracomment>
        <translation>ka: koeficijent okolne svjetlosti materijala (po RGB kanalu), u Ia ka</translation>
    </message>
    <message>
        <source>Errors and warnings of this session (View &gt; Messages)</source>
        <extracomment>``ask_unsaved(text) -&gt; "save" | "discard" | "cancel"`` (a dialog by default) open / new / save / recovery: the rules, without Qt (the dialogs are callbacks)</extracomment>
        <translation>Pogreške i upozorenja ove sesije (Prikaz &gt; Poruke)</translation>
    </message>
    <message>
        <source>Lambert: no specular term, no lobe</source>
        <extracomment>exponents drawn in grey for comparison</extracomment>
        <translation>Lambert: nema zrcalnog člana, nema režnja</translation>
    </message>
    <message>
        <source>Blinn-Phong (n.h)^n, n = {0}: angle between n and h; half-max {1} deg</source>
        <translation type="vanished">Blinn-Phong (n.h)^n, n = {0}: kut između n i h; poluširina {1}°</translation>
    </message>
    <message>
        <source>Blinn-Phong (n.h)^n, n = {0}: half-max {1} deg</source>
        <translation>Blinn-Phong (n.h)^n, n = {0}: poluširina {1}°</translation>
    </message>
    <message>
        <source>lecture: n fixed at 8</source>
        <translation>predavanje: n je fiksno 8</translation>
    </message>
    <message>
        <source>cos^n ({0}): half-maximum width {1} deg</source>
        <translation>cos^n ({0}): širina na pola maksimuma {1}°</translation>
    </message>
    <message>
        <source>angle between r and v (degrees)</source>
        <translation>kut između r i v (stupnjevi)</translation>
    </message>
    <message>
        <source>angle between n and h (degrees)</source>
        <translation>kut između n i h (stupnjevi)</translation>
    </message>
    <message>
        <source>cos^n for n = {0}: half-maximum width {1} deg</source>
        <translation type="vanished">cos^n za n = {0}: širina na pola visine {1}°</translation>
    </message>
    <message>
        <source>live (reduced size above {0}k px)</source>
        <translation>uživo (smanjena veličina iznad {0}k px)</translation>
    </message>
    <message>
        <source>STALE: the camera moved since (Compare again)
</source>
        <translation type="vanished">ZASTARJELO: kamera se pomaknula (Usporedi ponovno)
</translation>
    </message>
    <message>
        <source>  (at 1/{0} size)</source>
        <translation>  (na 1/{0} veličine)</translation>
    </message>
    <message>
        <source>  mean {0}  rmse {1}  p99 {2}  max {3}</source>
        <translation type="vanished">  srednja {0}  rmse {1}  p99 {2}  maks {3}</translation>
    </message>
    <message>
        <source>in 1/255, {0} px{1}</source>
        <translation>u 1/255, {0} px{1}</translation>
    </message>
    <message>
        <source>vs the exact surface, lit the same way</source>
        <translation>prema točnoj plohi, osvijetljenoj na isti način</translation>
    </message>
    <message>
        <source>(tessellation and interpolation error):</source>
        <translation type="vanished">(pogreška teselacije i interpolacije):</translation>
    </message>
    <message>
        <source>vs the correct lighting</source>
        <translation>prema ispravnom osvjetljenju</translation>
    </message>
    <message>
        <source>(inverse-transpose normals):</source>
        <translation>(normale inverznom transpozicijom):</translation>
    </message>
    <message>
        <source>  the same: every object uses</source>
        <translation>  isto: svaki objekt koristi</translation>
    </message>
    <message>
        <source>  the inverse transpose</source>
        <translation>  inverznu transpoziciju</translation>
    </message>
    <message>
        <source>off while both matrices are drawn: the arrows are coloured by matrix (legend in the view); pick one matrix to colour by angle error</source>
        <translation>isključeno dok su nacrtane obje matrice: strelice su obojene po matrici (legenda u prikazu); odaberite jednu matricu za bojenje po kutnoj pogrešci</translation>
    </message>
    <message>
        <source>colour each arrow by its angle to the exact normal (colour bar in the view)</source>
        <translation>oboji svaku strelicu po kutu prema točnoj normali (traka boja u prikazu)</translation>
    </message>
    <message>
        <source>Clear</source>
        <extracomment>the user-visible strings of this widget</extracomment>
        <translation>Očisti</translation>
    </message>
    <message>
        <source>Copy all</source>
        <translation>Kopiraj sve</translation>
    </message>
    <message>
        <source>{n} messages</source>
        <translation>{n} poruka</translation>
    </message>
    <message>
        <source>1 message</source>
        <translation>1 poruka</translation>
    </message>
    <message>
        <source>no messages</source>
        <translation>nema poruka</translation>
    </message>
    <message>
        <source>No errors or warnings so far.</source>
        <translation>Zasad nema pogrešaka ni upozorenja.</translation>
    </message>
    <message>
        <source>error (1/255)</source>
        <translation>pogreška (1/255)</translation>
    </message>
    <message>
        <source>lambert</source>
        <extracomment>every value a combo box of the panels offers, marked for lupdate</extracomment>
        <translation>Lambert (lambert)</translation>
    </message>
    <message>
        <source>phong</source>
        <translation>Phong (phong)</translation>
    </message>
    <message>
        <source>blinn-phong</source>
        <translation>Blinn-Phong (blinn-phong)</translation>
    </message>
    <message>
        <source>lecture</source>
        <translation>s predavanja (lecture)</translation>
    </message>
    <message>
        <source>vertex</source>
        <translation>po vrhovima (vertex)</translation>
    </message>
    <message>
        <source>fragment</source>
        <translation>po fragmentima (fragment)</translation>
    </message>
    <message>
        <source>inverse-transpose</source>
        <translation>inverzna transponirana (inverse-transpose)</translation>
    </message>
    <message>
        <source>ambient</source>
        <translation>ambijentalni</translation>
    </message>
    <message>
        <source>diffuse</source>
        <translation>difuzni</translation>
    </message>
    <message>
        <source>specular</source>
        <translation>zrcalni</translation>
    </message>
    <message>
        <source>sphere</source>
        <translation>kugla (sphere)</translation>
    </message>
    <message>
        <source>cylinder</source>
        <translation>valjak (cylinder)</translation>
    </message>
    <message>
        <source>cone</source>
        <translation>stožac (cone)</translation>
    </message>
    <message>
        <source>torus</source>
        <translation>torus (torus)</translation>
    </message>
    <message>
        <source>plane</source>
        <translation>ravnina (plane)</translation>
    </message>
    <message>
        <source>mesh</source>
        <translation>mreža iz datoteke (mesh)</translation>
    </message>
    <message>
        <source>analytic</source>
        <translation>analitičke (analytic)</translation>
    </message>
    <message>
        <source>computed</source>
        <translation>izračunate (computed)</translation>
    </message>
    <message>
        <source>file</source>
        <translation>iz datoteke (file)</translation>
    </message>
    <message>
        <source>shared</source>
        <translation>zajednička (shared)</translation>
    </message>
    <message>
        <source>split</source>
        <translation>razdvojene (split)</translation>
    </message>
    <message>
        <source>zero</source>
        <translation>nul-normala (zero)</translation>
    </message>
    <message>
        <source>both</source>
        <translation>obje (both)</translation>
    </message>
    <message>
        <source>vertices</source>
        <translation>u vrhovima (vertices)</translation>
    </message>
    <message>
        <source>faces</source>
        <translation>na plohama (faces)</translation>
    </message>
    <message>
        <source>brass</source>
        <translation>mjed</translation>
    </message>
    <message>
        <source>bronze</source>
        <translation>bronca</translation>
    </message>
    <message>
        <source>chrome</source>
        <translation>krom</translation>
    </message>
    <message>
        <source>copper</source>
        <translation>bakar</translation>
    </message>
    <message>
        <source>gold</source>
        <translation>zlato</translation>
    </message>
    <message>
        <source>silver</source>
        <translation>srebro</translation>
    </message>
    <message>
        <source>pewter</source>
        <translation>kositar</translation>
    </message>
    <message>
        <source>emerald</source>
        <translation>smaragd</translation>
    </message>
    <message>
        <source>jade</source>
        <translation>žad</translation>
    </message>
    <message>
        <source>obsidian</source>
        <translation>opsidijan</translation>
    </message>
    <message>
        <source>pearl</source>
        <translation>biser</translation>
    </message>
    <message>
        <source>ruby</source>
        <translation>rubin</translation>
    </message>
    <message>
        <source>turquoise</source>
        <translation>tirkiz</translation>
    </message>
    <message>
        <source>black_plastic</source>
        <translation>crna plastika</translation>
    </message>
    <message>
        <source>cyan_plastic</source>
        <translation>cijan plastika</translation>
    </message>
    <message>
        <source>green_plastic</source>
        <translation>zelena plastika</translation>
    </message>
    <message>
        <source>red_plastic</source>
        <translation>crvena plastika</translation>
    </message>
    <message>
        <source>white_plastic</source>
        <translation>bijela plastika</translation>
    </message>
    <message>
        <source>yellow_plastic</source>
        <translation>žuta plastika</translation>
    </message>
    <message>
        <source>black_rubber</source>
        <translation>crna guma</translation>
    </message>
    <message>
        <source>cyan_rubber</source>
        <translation>cijan guma</translation>
    </message>
    <message>
        <source>green_rubber</source>
        <translation>zelena guma</translation>
    </message>
    <message>
        <source>red_rubber</source>
        <translation>crvena guma</translation>
    </message>
    <message>
        <source>white_rubber</source>
        <translation>bijela guma</translation>
    </message>
    <message>
        <source>yellow_rubber</source>
        <translation>žuta guma</translation>
    </message>
    <message>
        <source>model (the model matrix M)</source>
        <translation>matrica modela (model)</translation>
    </message>
    <message>
        <source>point (light type)</source>
        <translation>točkasto (point)</translation>
    </message>
    <message>
        <source>directional (light type)</source>
        <translation>usmjereno (directional)</translation>
    </message>
    <message>
        <source>spot (light type)</source>
        <translation>reflektor (spot)</translation>
    </message>
    <message>
        <source>Probe a point (View &gt; Probe a point, or the key P) to see n, l, r, v and h there.</source>
        <extracomment>the colours of the arrows: the probe's 3D arrows' (n white, l yellow, r cyan, v magenta), h green, the lobe red (the Specular lobe chart's curve) the figure's background: the 3D view's, so the arrows' colours are the same there a vector leaving the plane by less than this (degrees) is said to lie in it the lobe is drawn where the factor is above this</extracomment>
        <translation>Odaberi točku sondom (Prikaz &gt; Sonda: točka plohe, ili tipka P) da vidiš n, l, r, v i h u njoj.</translation>
    </message>
    <message>
        <source>light {0} is off: light {1} shown</source>
        <translation>svjetlo {0} je isključeno: prikazano je svjetlo {1}</translation>
    </message>
    <message>
        <source>lobe: Blinn-Phong (n·h)^n round n, the half-vector's exponent n = {0}; here {1}</source>
        <translation>latica: Blinn-Phong (n·h)^n oko n, eksponent polovišnog vektora n = {0}; ovdje {1}</translation>
    </message>
    <message>
        <source>lobe: the lecture's (r·v)^8 round r; here {0}</source>
        <translation>latica: (r·v)^8 iz predavanja oko r; ovdje {0}</translation>
    </message>
    <message>
        <source>lobe: Phong (r·v)^n round r, n = {0}; here {1}</source>
        <translation>latica: Phong (r·v)^n oko r, n = {0}; ovdje {1}</translation>
    </message>
    <message>
        <source>n·l ≤ 0: the light is behind the surface here</source>
        <translation>n·l ≤ 0: svjetlo je ovdje iza plohe</translation>
    </message>
    <message>
        <source>dashed {0}: projected onto the plane of n and l; v leaves it by {1}° (α is the angle in space)</source>
        <translation>crtkano {0}: projicirano na ravninu n i l; v od nje odstupa za {1}° (α je kut u prostoru)</translation>
    </message>
    <message>
        <source>v lies in the plane of n and l</source>
        <translation>v leži u ravnini n i l</translation>
    </message>
    <message>
        <source>The plane of n and l at the probed point, as the lecture draws it:
the surface a line, n up, l towards the light, r its mirror image,
v towards the viewer, h halfway between l and v.
θ: between n and l (and n and r); α: between r and v.
Dashed: a vector out of the plane, projected onto it.
The red curve: the specular factor round r (Blinn-Phong: round n).</source>
        <extracomment>where a label may go when its place is taken: offsets in label widths and heights</extracomment>
        <translation>Ravnina vektora n i l u točki odabranoj sondom, kako je crta predavanje:
ploha je pravac, n gleda gore, l prema svjetlu, r je njegova zrcalna slika,
v prema promatraču, h na pola puta između l i v.
θ: između n i l (i između n i r); α: između r i v.
Crtkano: vektor izvan ravnine, projiciran na nju.
Crvena krivulja: zrcalni faktor oko r (Blinn-Phong: oko n).</translation>
    </message>
    <message>
        <source>no light on: no vectors to draw</source>
        <translation>nijedno svjetlo nije uključeno: nema vektora za crtanje</translation>
    </message>
    <message>
        <source>Colour the mesh by a point or cell array of its file: the mapped colour stands in for the colour of ka and kd (a grey material shows the map's own colours)</source>
        <extracomment>the colormaps offered (matplotlib's names; a file's other one is added when shown)</extracomment>
        <translation>Oboji mrežu poljem vrhova ili ćelija iz njezine datoteke: preslikana boja zamjenjuje boju od ka i kd (siv materijal pokazuje boje same mape)</translation>
    </message>
    <message>
        <source>colour by</source>
        <translation>boja prema</translation>
    </message>
    <message>
        <source>The colormap the array is mapped through (matplotlib's names)</source>
        <translation>Mapa boja kroz koju se polje preslikava (imena iz matplotliba)</translation>
    </message>
    <message>
        <source>colormap</source>
        <translation>mapa boja</translation>
    </message>
    <message>
        <source>material colour</source>
        <translation>boja materijala</translation>
    </message>
</context>
<context>
    <name>translation</name>
    <message>
        <source>first frame after {0} s</source>
        <translation>prva slika nakon {0} s</translation>
    </message>
</context>
</TS>
