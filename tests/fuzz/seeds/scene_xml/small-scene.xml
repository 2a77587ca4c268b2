<?xml version="1.0" encoding="utf-8"?>
<scene version="0.6.0">
	<default name="spp" value="4"/>
	<default name="res" value="16"/>
	<integrator type="path">
		<integer name="maxDepth" value="5"/>
	</integrator>
	<sensor type="perspective">
		<float name="fov" value="45"/>
		<transform name="toWorld">
			<lookat origin="0, 1, 5" target="0, 0.5, 0" up="0, 1, 0"/>
		</transform>
		<sampler type="independent">
			<integer name="sampleCount" value="$spp"/>
		</sampler>
		<film type="hdrfilm">
			<integer name="width" value="$res"/>
			<integer name="height" value="$res"/>
			<rfilter type="gaussian"/>
		</film>
	</sensor>
	<bsdf type="twosided" id="white">
		<bsdf type="diffuse">
			<texture name="reflectance" type="bitmap">
				<string name="filename" value="textures/grid.png"/>
				<string name="filterType" value="trilinear"/>
			</texture>
		</bsdf>
	</bsdf>
	<include filename="include.xml"/>
	<shape type="obj">
		<string name="filename" value="models/quad.obj"/>
		<transform name="toWorld">
			<scale value="2"/>
			<rotate x="1" angle="-90"/>
			<translate y="-0.5"/>
		</transform>
		<ref id="white"/>
	</shape>
	<shape type="sphere">
		<point name="center" x="0" y="0.5" z="0"/>
		<float name="radius" value="0.5"/>
		<bsdf type="roughconductor">
			<string name="material" value="Au"/>
			<float name="alpha" value="0.2"/>
		</bsdf>
	</shape>
	<shape type="rectangle">
		<transform name="toWorld">
			<matrix value="1 0 0 0  0 0 1 3  0 -1 0 0  0 0 0 1"/>
		</transform>
		<emitter type="area">
			<rgb name="radiance" value="5, 4, 3"/>
		</emitter>
	</shape>
	<emitter type="point">
		<spectrum name="intensity" value="10"/>
		<point name="position" x="1" y="2" z="1"/>
	</emitter>
	<emitter type="constant">
		<blackbody name="radiance" temperature="5000" scale="0.1"/>
	</emitter>
</scene>
