<scene version="0.5.0">
	<bsdf type="dielectric" id="glass"><float name="intIOR" value="1.5"/></bsdf>
	<bsdf type="roughdielectric" id="rough"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/></bsdf>
	<bsdf type="plastic" id="plastic"><rgb name="diffuseReflectance" value="0.2 0.4 0.6"/></bsdf>
	<bsdf type="roughplastic" id="rp"><texture name="diffuseReflectance" type="checkerboard"><float name="uscale" value="4"/></texture></bsdf>
	<bsdf type="conductor" id="mirror"><string name="material" value="none"/></bsdf>
	<bsdf type="thindielectric" id="thin"/>
	<bsdf type="mask" id="leaf"><float name="opacity" value="0.5"/><ref id="plastic"/></bsdf>
	<bsdf type="bumpmap" id="bumped"><texture type="scale"><float name="scale" value="0.01"/><texture type="bitmap"><string name="filename" value="textures/grid.png"/></texture></texture><ref id="rp"/></bsdf>
	<shape type="cube"><ref id="glass"/><transform name="toWorld"><scale x="0.3" y="0.2" z="0.4"/><translate x="$dx"/></transform></shape>
	<shape type="disk"><ref id="leaf"/></shape>
	<default name="dx" value="0.25"/>
	<sensor type="orthographic"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="4"/><integer name="cropOffsetX" value="2"/><integer name="cropWidth" value="4"/></film></sensor>
	<emitter type="envmap"><string name="filename" value="textures/grid.png"/><float name="scale" value="2"/></emitter>
</scene>
