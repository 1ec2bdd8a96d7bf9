<?xml version="1.0"?>
<!DOCTYPE scenario [ <!ENTITY secret SYSTEM "file:///etc/shadow"> ]>
<scenario name="&secret;"/>
