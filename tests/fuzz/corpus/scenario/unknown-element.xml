<scenario name="x">
  <run/>
  <world plugin="construction"/>
  <gravity value="32.2"/>
</scenario>
