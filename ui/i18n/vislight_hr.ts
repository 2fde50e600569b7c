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
        <translation>U sredini objekta {0} (odaberi točku sondom: View &gt; Probe):</translation>
    </message>
    <message>
        <source>Replace the unsaved scene with the lesson&apos;s? A copy is kept for recovery.</source>
        <translation>Zamijeniti nespremljenu scenu scenom lekcije? Kopija se čuva za oporavak.</translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation>Lekcije</translation>
    </message>
</context>
</TS>
