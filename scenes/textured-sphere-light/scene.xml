<?xml version="1.0" encoding="utf-8"?>
<!-- A sphere light whose radiance is a checkerboard (black and 20, four times finer than the
     default) above a diffuse floor, seen by a camera that sees both. Every strategy that
     samples a point on the light (next-event estimation, emitted light paths) must read the
     texture at the same uv that a ray hitting that point reads; otherwise path and bdpt
     disagree and the floor gets the wrong light. -->
<scene version="0.6.0">
	<default name="integrator" value="path"/>
	<default name="spp" value="256"/>
	<default name="maxDepth" value="2"/>
	<default name="width" value="64"/>
	<default name="height" value="64"/>

	<integrator type="$integrator">
		<integer name="maxDepth" value="$maxDepth"/>
	</integrator>

	<sensor type="perspective">
		<float name="fov" value="45"/>
		<transform name="toWorld">
			<lookat origin="0, 1.2, 3" target="0, 0.3, 0" up="0, 1, 0"/>
		</transform>
		<sampler type="independent">
			<integer name="sampleCount" value="$spp"/>
		</sampler>
		<film type="hdrfilm">
			<integer name="width" value="$width"/>
			<integer name="height" value="$height"/>
			<rfilter type="box"/>
		</film>
	</sensor>

	<!-- the floor, y = 0, x and z in [-2, 2] -->
	<shape type="rectangle">
		<transform name="toWorld"><scale value="2"/><rotate x="1" angle="-90"/></transform>
		<bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
	</shape>

	<!-- the light: radius 0.4, centre 0.7 above the floor -->
	<shape type="sphere">
		<point name="center" x="0" y="0.7" z="0"/>
		<float name="radius" value="0.4"/>
		<bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
		<emitter type="area">
			<texture type="checkerboard" name="radiance">
				<rgb name="color0" value="0"/>
				<rgb name="color1" value="20"/>
				<float name="uscale" value="4"/>
				<float name="vscale" value="4"/>
			</texture>
		</emitter>
	</shape>
</scene>
