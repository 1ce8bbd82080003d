<?xml version="1.0" encoding="UTF-8"?>
<!--
  The <Security> section of one identity (@NAME@), rendered by services/security/make-team-certs.
  Combine it with a transport configuration:
    CYCLONEDDS_URI=file://<repo>/config/cyclonedds-loopback.xml,file://@DIR@/@NAME@.xml
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <Security>
      <Authentication>
        <IdentityCA>file:@DIR@/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:@DIR@/@NAME@_cert.pem</IdentityCertificate>
        <PrivateKey>file:@DIR@/@NAME@_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <PermissionsCA>file:@DIR@/permissions_ca.pem</PermissionsCA>
        <Governance>file:@DIR@/governance.p7s</Governance>
        <Permissions>file:@DIR@/@NAME@_permissions.p7s</Permissions>
      </AccessControl>
    </Security>
  </Domain>
</CycloneDDS>
