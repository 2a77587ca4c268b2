<?xml version="1.0" encoding="utf-8"?>
<!-- lightpath's own Cornell box: the classic room (white floor, ceiling and back wall, red left
     wall, green right wall, two white boxes, a small light under the ceiling), written for this
     project as unit primitives. Parameters: integrator, spp, maxDepth, width, height. -->
<scene version="0.6.0">
	<default name="integrator" value="bdpt"/>
	<default name="spp" value="128"/>
	<default name="maxDepth" value="-1"/>
	<default name="width" value="256"/>
	<default name="height" value="256"/>

	<integrator type="$integrator">
		<integer name="maxDepth" value="$maxDepth"/>
	</integrator>

	<sensor type="perspective">
		<float name="fov" value="39.3"/>
		<transform name="toWorld">
			<lookat origin="0, 1, 3.9" target="0, 1, 0" up="0, 1, 0"/>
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

	<bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.73, 0.71, 0.68"/></bsdf>
	<bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.63, 0.06, 0.05"/></bsdf>
	<bsdf type="diffuse" id="green"><rgb name="reflectance" value="0.15, 0.45, 0.09"/></bsdf>

	<!-- The room spans x in [-1, 1], y in [0, 2], z in [-1, 1]; every wall faces inwards. -->
	<shape type="rectangle"> <!-- floor, normal +y -->
		<transform name="toWorld"><rotate x="1" angle="-90"/></transform>
		<ref id="white"/>
	</shape>
	<shape type="rectangle"> <!-- ceiling, normal -y -->
		<transform name="toWorld"><rotate x="1" angle="90"/><translate y="2"/></transform>
		<ref id="white"/>
	</shape>
	<shape type="rectangle"> <!-- back wall, normal +z -->
		<transform name="toWorld"><translate y="1" z="-1"/></transform>
		<ref id="white"/>
	</shape>
	<shape type="rectangle"> <!-- left wall (x = -1), normal +x -->
		<transform name="toWorld"><rotate y="1" angle="90"/><translate x="-1" y="1"/></transform>
		<ref id="red"/>
	</shape>
	<shape type="rectangle"> <!-- right wall (x = 1), normal -x -->
		<transform name="toWorld"><rotate y="1" angle="-90"/><translate x="1" y="1"/></transform>
		<ref id="green"/>
	</shape>
	<shape type="cube"> <!-- short box -->
		<transform name="toWorld">
			<scale x="0.3" y="0.3" z="0.3"/><rotate y="1" angle="-17"/><translate x="0.33" y="0.3" z="0.37"/>
		</transform>
		<ref id="white"/>
	</shape>
	<shape type="cube"> <!-- tall box -->
		<transform name="toWorld">
			<scale x="0.3" y="0.6" z="0.3"/><rotate y="1" angle="19"/><translate x="-0.34" y="0.6" z="-0.29"/>
		</transform>
		<ref id="white"/>
	</shape>
	<shape type="rectangle"> <!-- light, just below the ceiling, facing down -->
		<transform name="toWorld">
			<scale x="0.23" y="0.19"/><rotate x="1" angle="90"/><translate y="1.98" z="-0.03"/>
		</transform>
		<bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>
		<emitter type="area"><rgb name="radiance" value="17, 12, 4"/></emitter>
	</shape>
</scene>
