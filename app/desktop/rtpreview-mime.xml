<?xml version="1.0" encoding="UTF-8"?>
<!-- The .rt scene type (README "Scene format"). shared-mime-info already maps *.rt to
     text/vnd.rn-realtext (RealText, which starts with a <window> tag), so the glob outweighs its
     default weight of 50 and the content rules recognise a scene by its first element. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-rt-scene">
    <comment>ray tracer scene</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.rt" weight="60"/>
    <magic priority="60">
      <match type="string" offset="0" value="A "/>
      <match type="string" offset="0" value="A&#9;"/>
      <match type="string" offset="0" value="C "/>
      <match type="string" offset="0" value="L "/>
      <match type="string" offset="0" value="sp "/>
      <match type="string" offset="0" value="pl "/>
      <match type="string" offset="0" value="cy "/>
      <match type="string" offset="0" value="co "/>
      <match type="string" offset="0" value="# rtpreview"/>
    </magic>
  </mime-type>
</mime-info>
