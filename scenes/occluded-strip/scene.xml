<?xml version="1.0" encoding="utf-8"?>
<!-- A scene built to break an importance cache that has no uniform share (PCBPT). A thin wall
     splits a floor into a wide room B and a narrow corridor A, each lit by its own lamp, and the
     camera looks down on both. With very few cache records per pass (cacheRatio of about one
     sensor path), the records usually all lie in B; a query point in A then mixes records that
     saw only B's emitter vertices, so A's own emitter vertices, which it sees, get probability
     zero: without a uniform share the corridor loses its s >= 2, t >= 2 light. -->
<scene version="0.6.0">
	<default name="integrator" value="pcbpt"/>
	<default name="spp" value="64"/>
	<default name="maxDepth" value="5"/>
	<default name="width" value="64"/>
	<default name="height" value="64"/>

	<integrator type="$integrator">
		<integer name="maxDepth" value="$maxDepth"/>
	</integrator>

	<sensor type="perspective">
		<float name="fov" value="45"/>
		<transform name="toWorld">
			<lookat origin="0, 3, 0" target="0, 0, 0" up="0, 0, 1"/>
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

	<bsdf type="twosided" id="white"><bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></bsdf>

	<!-- the floor, y = 0, x and z in [-1, 1] -->
	<shape type="rectangle">
		<transform name="toWorld"><rotate x="1" angle="-90"/></transform>
		<ref id="white"/>
	</shape>
	<!-- the thin wall at x = 0.8 and the corridor's outer wall at x = 1, both 1 high -->
	<shape type="rectangle">
		<transform name="toWorld"><scale y="0.5"/><rotate y="1" angle="90"/><translate x="0.8" y="0.5"/></transform>
		<ref id="white"/>
	</shape>
	<shape type="rectangle">
		<transform name="toWorld"><scale y="0.5"/><rotate y="1" angle="90"/><translate x="1" y="0.5"/></transform>
		<ref id="white"/>
	</shape>
	<!-- lamps facing down: a small one in corridor A, a wider one in room B -->
	<shape type="rectangle">
		<transform name="toWorld"><scale x="0.05" y="0.3"/><rotate x="1" angle="90"/><translate x="0.9" y="0.9"/></transform>
		<emitter type="area"><rgb name="radiance" value="20"/></emitter>
	</shape>
	<shape type="rectangle">
		<transform name="toWorld"><scale x="0.4" y="0.4"/><rotate x="1" angle="90"/><translate x="-0.2" y="0.9"/></transform>
		<emitter type="area"><rgb name="radiance" value="5"/></emitter>
	</shape>
</scene>
