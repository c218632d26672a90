<?xml version="1.0" ?>
<!-- A Continuous-CBS grid map, 8 columns x 5 rows: 1 = blocked. -->
<root>
	<map>
		<width>8</width>
		<height>5</height>
		<grid width="8" height="5">
			<row>0 0 0 0 0 0 0 0</row>
			<row>0 1 1 0 0 1 0 0</row>
			<row>0 1 1 0 0 1 0 0</row>
			<row>0 0 0 0 0 1 0 0</row>
			<row>0 0 0 0 0 0 0 0</row>
		</grid>
	</map>
</root>
