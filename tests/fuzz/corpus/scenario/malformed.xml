<scenario name="broken">
  <run seed="1">
</scenario>
