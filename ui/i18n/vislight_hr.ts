<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="hr_HR">
<context>
    <name></name>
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
        <source>Bring back the lesson&apos;s own scene</source>
        <translation>Vrati izvornu scenu lekcije</translation>
    </message>
    <message>
        <source>Ticked while the task is met</source>
        <translation>Označeno dok je zadatak ispunjen</translation>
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
        <source>At the probed point of object {0}:</source>
        <translation>U točki objekta {0} odabranoj sondom:</translation>
    </message>
    <message>
        <source>At the middle of object {0} (probe a point: View &gt; Probe):</source>
        <translation>U sredini objekta {0} (odaberi točku sondom: Prikaz &gt; Sonda):</translation>
    </message>
    <message>
        <source>Replace the unsaved scene with the lesson&apos;s? A copy is kept for recovery.</source>
        <translation>Zamijeniti nespremljenu scenu scenom lekcije? Kopija se čuva za oporavak.</translation>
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
        <extracomment>the largest view (pixels) for which the error is recomputed after every change</extracomment>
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
        <source>live (reduced size above {0}k px)</source>
        <translation>uživo (smanjena veličina iznad {0}k px)</translation>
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
        <source>STALE: the camera moved since (Compare again)
</source>
        <translation>ZASTARJELO: kamera se pomaknula (Usporedi ponovno)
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
        <source>  (at 1/{0} size)</source>
        <translation>  (na 1/{0} veličine)</translation>
    </message>
    <message>
        <source>  mean {0}  rmse {1}  p99 {2}  max {3}</source>
        <translation>  srednja {0}  rmse {1}  p99 {2}  maks {3}</translation>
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
        <translation>(pogreška teselacije i interpolacije):</translation>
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
        <source>no reference: {0}</source>
        <translation>nema reference: {0}</translation>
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
        <source>(the arrows overlay, vislight/render/arrows.py, is not installed yet: these settings are saved with the scene)</source>
        <translation>(prikaz strelica, vislight/render/arrows.py, još nije instaliran: ove se postavke spremaju sa scenom)</translation>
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
        <source>off while both matrices are drawn: the arrows are coloured by matrix (legend in the view); pick one matrix to colour by angle error</source>
        <translation>isključeno dok su nacrtane obje matrice: strelice su obojene po matrici (legenda u prikazu); odaberite jednu matricu za bojenje po kutnoj pogrešci</translation>
    </message>
    <message>
        <source>colour each arrow by its angle to the exact normal (colour bar in the view)</source>
        <translation>oboji svaku strelicu po kutu prema točnoj normali (traka boja u prikazu)</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Dodaj</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Ukloni</translation>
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
        <source>(no label)</source>
        <translation>(bez oznake)</translation>
    </message>
    <message>
        <source>label</source>
        <translation>oznaka</translation>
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
        <source>scale</source>
        <extracomment>rotation sliders: degrees per pixel of a drag (the slider&apos;s width would be ~2.4 deg/px)</extracomment>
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
(vs the exact surface; vislight normals)
  model matrix M      {0} deg
  inverse transpose   {1} deg</source>
        <translation>najveća pogreška kuta normala
(prema točnoj plohi; vislight normals)
  matrica modela M    {0} deg
  inverzna transp.    {1} deg</translation>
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
        <extracomment>slider positions between the ends of a QtSliderEdit&apos;s range value change per pixel of a mouse drag (None: Qt&apos;s, the slider&apos;s width spans the range)</extracomment>
        <translation>odaberi boju</translation>
    </message>
</context>
</TS>
