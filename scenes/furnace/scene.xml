<?xml version="1.0" encoding="utf-8"?>
<!-- Furnace test: a closed box whose inside surfaces all emit radiance `Le` and reflect
     diffusely with albedo `albedo`. Seen from anywhere inside, every pixel converges to
     Le / (1 - albedo) (the Neumann series Le * sum albedo^k).
     shape: cube (default) or sphere, the unit sphere inscribed in the cube. Between two points
     of a sphere of radius R, cos * cos / dist^2 is the constant 1 / (4 R^2), so inside the
     sphere connections and direct light carry no noise from the geometric term. -->
<scene version="0.6.0">
	<default name="integrator" value="path"/>
	<default name="spp" value="64"/>
	<default name="albedo" value="0.5"/>
	<default name="Le" value="1"/>
	<default name="maxDepth" value="-1"/>
	<default name="width" value="32"/>
	<default name="height" value="32"/>
	<default name="shape" value="cube"/>
	<default name="fov" value="70"/>
	<default name="sampler" value="independent"/>

	<integrator type="$integrator">
		<integer name="maxDepth" value="$maxDepth"/>
	</integrator>

	<sensor type="perspective">
		<float name="fov" value="$fov"/>
		<transform name="toWorld">
			<lookat origin="0.2, -0.3, 0.5" target="-0.4, 0.2, -1" up="0, 1, 0"/>
		</transform>
		<sampler type="$sampler">
			<integer name="sampleCount" value="$spp"/>
		</sampler>
		<film type="hdrfilm">
			<integer name="width" value="$width"/>
			<integer name="height" value="$height"/>
			<rfilter type="box"/>
		</film>
	</sensor>

	<shape type="$shape">
		<boolean name="flipNormals" value="true"/>
		<bsdf type="diffuse"><float name="reflectance" value="$albedo"/></bsdf>
		<emitter type="area"><float name="radiance" value="$Le"/></emitter>
	</shape>
</scene>
